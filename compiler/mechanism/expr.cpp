#include "compiler/mechanism/expr.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "compiler/spec/suggest.h"

namespace sinew {

ExprScope::ExprScope() { symbols["pi"] = GiNaC::Pi; }

bool is_reserved_name(const std::string& name) {
  // GiNaC's parser reads these four as constants before looking at the symbol table
  return name == "pi" || name == "Pi" || name == "I" || name == "Euler" || name == "Catalan";
}

namespace {

std::string known_names(const ExprScope& scope) {
  std::ostringstream s;
  bool first = true;
  for (const auto& [name, value] : scope.symbols) {
    s << (first ? "" : ", ") << name;
    first = false;
  }
  return s.str();
}

std::vector<std::string> defined_names(const ExprScope& scope) {
  std::vector<std::string> names;
  for (const auto& [name, value] : scope.symbols) names.push_back(name);
  return names;
}

// GiNaC reports an unknown name as: find_or_insert_symbol: symbol "b" not found
std::string quoted_name(const std::string& what) {
  const auto open = what.find('"');
  const auto close = open == std::string::npos ? open : what.find('"', open + 1);
  if (close == std::string::npos) return {};
  return what.substr(open + 1, close - open - 1);
}

// GiNaC's parse_error text is "GiNaC: parse error at line L, column C: <reason>\n[<source>]";
// the position is within the expression string and always 0 here, so keep only the reason.
std::string parse_reason(const std::string& what) {
  const std::string first_line = what.substr(0, what.find('\n'));
  const auto column = first_line.find("column");
  const auto colon = column == std::string::npos ? column : first_line.find(": ", column);
  return colon == std::string::npos ? first_line : first_line.substr(colon + 2);
}

}  // namespace

GiNaC::ex parse_expr(const std::string& text, const ExprScope& scope, const SourceLoc& loc,
                     const std::string& element) {
  if (text.find_first_not_of(" \t") == std::string::npos)
    throw UserError(loc, element, "empty expression",
                    "write a number or an expression such as 0.75*r_c");
  GiNaC::parser reader(scope.symbols, /*strict=*/true);
  try {
    return exact_numbers(reader(text));
  } catch (const GiNaC::parse_error& e) {
    throw UserError(loc, element,
                    "cannot parse expression '" + text + "': " + parse_reason(e.what()),
                    "expressions use + - * / ^, parentheses, numbers, parameters, pi and functions "
                    "such as sqrt, sin, cos, atan2");
  } catch (const std::invalid_argument& e) {
    const std::string name = quoted_name(e.what());
    if (name.empty())
      throw UserError(loc, element, "cannot parse expression '" + text + "': " + e.what(),
                      "check the expression's syntax");
    if (scope.later_params.count(name))
      throw UserError(loc, element,
                      "parameter '" + name + "' is used before it is defined (in '" + text + "')",
                      "a parameter may only use parameters listed above it: move '" + name +
                          "' further up under 'parameters:'");
    if (scope.coordinates.count(name))
      throw UserError(loc, element,
                      "'" + name +
                          "' is a joint coordinate; spec values may only use parameters "
                          "(in '" +
                          text + "')",
                      "geometry is given at q = 0; the builder adds the joint motion");
    throw UserError(loc, element, "unknown name '" + name + "' in expression '" + text + "'",
                    did_you_mean(name, defined_names(scope)) +
                        "define it under 'parameters:' or fix the spelling (known: " +
                        known_names(scope) + ")");
  } catch (const std::exception& e) {
    // GiNaC evaluates while it parses: 1/0 throws a pole_error here
    throw UserError(loc, element, "cannot evaluate expression '" + text + "': " + e.what(),
                    "fix the expression so that it has a finite value");
  }
}

GiNaC::ex number_ex(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 9007199254740992.0)  // 2^53
    return GiNaC::numeric(static_cast<long>(v));
  if (!std::isfinite(v)) return GiNaC::numeric(v);
  // the shortest decimal that reads back as v: 0.029 -> "0.029" -> 29/1000
  char buf[40];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  // buf is [-]d.ddde[+-]x: mantissa digits over a power of ten
  const std::string text = buf;
  const auto e_pos = text.find('e');
  std::string mantissa = text.substr(0, e_pos);
  const long exponent = std::strtol(text.c_str() + e_pos + 1, nullptr, 10);
  const bool negative = mantissa[0] == '-';
  if (negative) mantissa.erase(0, 1);
  const auto dot = mantissa.find('.');
  long shift = exponent;
  if (dot != std::string::npos) {
    shift -= static_cast<long>(mantissa.size() - dot - 1);
    mantissa.erase(dot, 1);
  }
  GiNaC::numeric r(mantissa.c_str());
  const GiNaC::numeric scale = GiNaC::numeric(10).power(GiNaC::numeric(shift >= 0 ? shift : -shift));
  r = shift >= 0 ? r * scale : r / scale;
  return negative ? -r : r;
}

GiNaC::ex exact_numbers(const GiNaC::ex& e) {
  struct : GiNaC::map_function {
    GiNaC::ex operator()(const GiNaC::ex& x) override {
      if (GiNaC::is_a<GiNaC::numeric>(x)) {
        const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(x);
        if (n.is_real() && !n.is_rational()) return number_ex(n.to_double());
        return x;
      }
      return x.map(*this);
    }
  } to_exact;
  return to_exact(e);
}

bool real_value(const GiNaC::ex& e, const GiNaC::exmap& values, double* out) {
  try {
    const GiNaC::ex r = e.subs(values).evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(r)) return false;
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(r);
    if (!n.is_real()) return false;
    const double d = n.to_double();
    if (!std::isfinite(d)) return false;
    *out = d;
    return true;
  } catch (const std::exception&) {
    return false;  // e.g. a pole reached by substitution: a/(b - 1) at b = 1
  }
}

}  // namespace sinew
