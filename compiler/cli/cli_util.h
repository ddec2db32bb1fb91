// Small parsing helpers shared by the sinew subcommands. Errors are UserErrors without a
// file location ("<command line>"), naming the option.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace CLI {
class App;
}
namespace sinew {
enum class DynamicsMode;  // compiler/model/symbolic_model.h
}

namespace sinew::cli {

// "0.1,-0.2,3" -> {0.1, -0.2, 3}; option names the flag for messages (e.g. "--q").
std::vector<double> parse_vector(const std::string& text, const std::string& option);

// {"K=20000", "r_d=0.003"} -> map; option names the flag.
std::map<std::string, double> parse_assignments(const std::vector<std::string>& items,
                                                const std::string& option);

// A strict double: the whole string, finite.
double parse_number(const std::string& text, const std::string& what);

// --dynamics auto|on|off (compile, eval, verify): whether the dynamics kernels (mass_matrix,
// bias, ...) are derived. auto: when the spec has loops, contacts, actuators, floating
// joints or is spatial (compiler/model/build.cpp).
void add_dynamics_option(CLI::App& sub, std::string& value);
DynamicsMode dynamics_mode(const std::string& value);

}  // namespace sinew::cli
