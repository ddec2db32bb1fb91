// The sinew program: parses the command line, runs the command, reports errors and returns
// the exit status (program.cpp; main.cpp is only its caller).
#pragma once

namespace sinew::cli {

int run_program(int argc, char** argv);

}  // namespace sinew::cli
