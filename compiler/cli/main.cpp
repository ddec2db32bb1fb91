// sinew: the command-line program (compiler/cli/program.cpp; the commands are cmd_*.cpp).
#include "compiler/cli/program.h"

int main(int argc, char** argv) { return sinew::cli::run_program(argc, argv); }
