#include "compiler/cli/cli_util.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include <CLI/CLI.hpp>

#include "compiler/diagnostics.h"
#include "compiler/model/symbolic_model.h"

namespace sinew::cli {

double parse_number(const std::string& text, const std::string& what) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw UserError({}, what, "'" + text + "' is not a finite number",
                    "write a decimal number such as 0.25 or -1.5e-3");
  return v;
}

std::vector<double> parse_vector(const std::string& text, const std::string& option) {
  std::vector<double> out;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos
                                                                           : comma - start);
    out.push_back(parse_number(item, option + " entry " + std::to_string(out.size() + 1)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::map<std::string, double> parse_assignments(const std::vector<std::string>& items,
                                                const std::string& option) {
  std::map<std::string, double> out;
  for (const std::string& item : items) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UserError({}, option + " " + item, "expected name=value",
                      "for example " + option + " K=20000");
    const std::string name = item.substr(0, eq);
    if (out.count(name))
      throw UserError({}, option + " " + item, "'" + name + "' is given twice",
                      "give each name once");
    out[name] = parse_number(item.substr(eq + 1), option + " " + name);
  }
  return out;
}

void add_dynamics_option(CLI::App& sub, std::string& value) {
  sub.add_option("--dynamics", value,
                 "auto: dynamics kernels (mass_matrix, bias, ...) when the spec has loops, "
                 "contacts, actuators, floating joints or is spatial; on; off")
      ->check(CLI::IsMember({"auto", "on", "off"}));
}

DynamicsMode dynamics_mode(const std::string& value) {
  return value == "on" ? DynamicsMode::On : value == "off" ? DynamicsMode::Off : DynamicsMode::Auto;
}

}  // namespace sinew::cli
