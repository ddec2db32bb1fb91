// sinew: the command-line program. Subcommands are wired in compiler/cli/commands.cpp.
#include <cstdio>
int main() { std::puts("sinew: not wired yet"); return 1; }
