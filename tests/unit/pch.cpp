// The translation unit that builds the test executables' shared precompiled header
// (tests/CMakeLists.txt); it holds no tests.
