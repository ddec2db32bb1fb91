// The source text of sincos4, the helper that EmitOptions::vector_trig puts in front of the
// generated code (compiler/codegen/emit_cpp.cpp): sin and cos of four arguments at once.
//
// Three paths, chosen by the preprocessor where the generated file is compiled:
//  - SINEW_LIBMVEC with AVX2 on x86-64 glibc: glibc's vector functions (libmvec, at most
//    4 ulp); link with -lmvec.
//  - AVX2 and FMA on x86-64 (-mavx2 -mfma or -march=...): an inline polynomial, at most
//    2 ulp in our measurements (tests/unit/test_codegen_vector_trig.cpp). It exists because
//    the libraries cost more than the rest of a small kernel: the latency of one libmvec
//    sin + cos of 4 arguments is ~21 ns against ~15 ns for this one, while the other 160
//    operations of the chain_7 mass matrix and gravity take ~23 ns; SLEEF 3.5's
//    sincosd4_u10avx2 was slower than libmvec; and an inline function lets the compiler
//    overlap it with the code around it. docs/codegen.md has the numbers.
//  - anything else: std::sin and std::cos, one argument at a time.
#pragma once

namespace sinew::codegen {

// Ends with a blank line; no indentation (the layout indents the braces itself).
const char* sincos4_source();

}  // namespace sinew::codegen
