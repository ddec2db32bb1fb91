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

// Decimal digits before the point of a literal such as 123.4e5 (no overflow for long ones).
double digits_of_literal(const std::string& literal) {
  const size_t point = literal.find_first_of(".eE");
  double digits = static_cast<double>(point == std::string::npos ? literal.size() : point);
  const size_t e = literal.find_first_of("eE");
  if (e != std::string::npos) digits += std::fabs(std::strtod(literal.c_str() + e + 1, nullptr));
  return digits;
}

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// The expression as written, shortened for messages.
std::string shown(const std::string& text) {
  return text.size() <= 60 ? text : text.substr(0, 57) + "...";
}

// Nesting of brackets and runs of unary signs, each a recursion level of GiNaC's parser.
void check_nesting(const std::string& text, const SourceLoc& loc, const std::string& element) {
  int depth = 0, max_depth = 0, unary = 0;
  char prev = '(';  // the last character that is not white space
  for (char c : text) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') continue;
    if (c == '(' || c == '[' || c == '{') max_depth = std::max(max_depth, ++depth);
    if (c == ')' || c == ']' || c == '}') --depth;
    if ((c == '-' || c == '+') && std::string("([{,^*/+-").find(prev) != std::string::npos) ++unary;
    prev = c;
  }
  if (max_depth > kMaxExprNesting || unary > kMaxExprNesting)
    throw UserError(loc, element,
                    "expression '" + shown(text) + "' is nested too deeply (" +
                        std::to_string(std::max(max_depth, unary)) + (max_depth >= unary ? " levels of brackets" : " unary signs") +
                        ", at most " + std::to_string(kMaxExprNesting) + ")",
                    "write the value as a number, or define parts of it as parameters");
}

// A size bound of every subexpression: v its value where known (NaN otherwise), digits an
// upper bound of |log10 |value|| of the exact numbers GiNaC would compute for it.
struct Size {
  double v = NAN;
  double digits = 0;
};

class SizeCheck {
 public:
  SizeCheck(const std::string& text, const SourceLoc& loc, const std::string& element,
            const std::map<GiNaC::ex, double, GiNaC::ex_is_less>& values)
      : text_(text), loc_(loc), element_(element), values_(values) {}

  Size walk(const GiNaC::ex& e) const {
    Size s = size_of(e);
    if (s.digits > kMaxExprDigits)
      fail("a number in it has more than " + std::to_string(static_cast<int>(kMaxExprDigits)) +
           " digits");
    return s;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw UserError(loc_, element_, "expression '" + shown(text_) + "' is too large to evaluate: " + why,
                    "spec values are numbers of ordinary size: write the value as a number, or "
                    "use smaller exponents and arguments");
  }
  static double digits_of(double v) {
    return v == 0 || !std::isfinite(v) ? 0 : std::fabs(std::log10(std::fabs(v)));
  }
  Size size_of(const GiNaC::ex& e) const {
    using namespace GiNaC;
    Size s;
    const auto known = values_.find(e);
    if (known != values_.end()) {
      s.v = known->second;
      s.digits = digits_of(s.v);
    } else if (is_a<numeric>(e)) {
      const numeric& n = ex_to<numeric>(e);
      s.v = n.is_real() ? n.to_double() : NAN;
      s.digits = digits_of(s.v);
    } else if (is_a<symbol>(e) || is_a<constant>(e) || is_a<wildcard>(e)) {
      s.v = is_a<constant>(e) ? ex_to<numeric>(evalf(e)).to_double() : 1.0;
      s.digits = digits_of(s.v);
    } else if (is_a<add>(e) || is_a<mul>(e)) {
      s.v = is_a<add>(e) ? 0.0 : 1.0;
      for (size_t i = 0; i < e.nops(); ++i) {
        const Size c = walk(e.op(i));
        s.v = is_a<add>(e) ? s.v + c.v : s.v * c.v;
        s.digits = is_a<add>(e) ? std::max(s.digits, c.digits) : s.digits + c.digits;
      }
      if (is_a<add>(e)) s.digits += std::log10(static_cast<double>(e.nops()));
    } else if (is_a<power>(e)) {
      const Size b = walk(e.op(0)), x = walk(e.op(1));
      const bool too_big = std::isnan(x.v) ? x.digits > 3 : !(std::fabs(x.v) <= kMaxExprExponent);
      if (too_big)
        fail("an exponent of " + (std::isfinite(x.v) ? number_text(x.v) : std::string("unbounded size")) +
             " (at most " + std::to_string(static_cast<int>(kMaxExprExponent)) + ")");
      s.v = std::pow(b.v, x.v);
      s.digits = std::isfinite(x.v) ? std::fabs(x.v) * b.digits : b.digits;
    } else if (is_a<function>(e)) {
      const std::string name = ex_to<function>(e).get_name();
      std::vector<Size> args;
      for (size_t i = 0; i < e.nops(); ++i) args.push_back(walk(e.op(i)));
      if (name == "factorial" || name == "doublefactorial" || name == "binomial" ||
          name == "tgamma" || name == "lgamma" || name == "beta" || name == "psi" ||
          name == "zeta" || name == "harmonic" || name == "bernoulli" || name == "fibonacci")
        for (const Size& a : args)
          if (!(std::fabs(a.v) <= kMaxExprExponent) || a.digits > 4)
            fail(name + " of an argument beyond " +
                 std::to_string(static_cast<int>(kMaxExprExponent)));
      for (const Size& a : args) s.digits = std::max(s.digits, a.digits);
      if (name == "exp" && args.size() == 1 && std::isfinite(args[0].v))
        s.digits = std::max(s.digits, std::fabs(args[0].v) / std::log(10.0));
    } else {
      for (size_t i = 0; i < e.nops(); ++i) s.digits = std::max(s.digits, walk(e.op(i)).digits);
    }
    return s;
  }

  const std::string& text_;
  const SourceLoc& loc_;
  const std::string& element_;
  const std::map<GiNaC::ex, double, GiNaC::ex_is_less>& values_;
};

// Parses a copy of the expression in which every number is a symbol (so GiNaC computes
// nothing), then bounds the size of what the real parse would compute. A copy that does
// not parse is left to the real parser, which reports the mistake.
void check_size(const std::string& text, const ExprScope& scope, const GiNaC::exmap* defaults,
                const SourceLoc& loc, const std::string& element) {
  GiNaC::symtab table = scope.symbols;
  std::map<GiNaC::ex, double, GiNaC::ex_is_less> values;
  if (defaults)
    for (const auto& [sym, value] : *defaults)
      if (GiNaC::is_a<GiNaC::numeric>(value) && GiNaC::ex_to<GiNaC::numeric>(value).is_real())
        values[sym] = GiNaC::ex_to<GiNaC::numeric>(value).to_double();
  std::string shadow;
  size_t i = 0;
  int literals = 0;
  auto is_digit = [&](size_t k) { return k < text.size() && std::isdigit(static_cast<unsigned char>(text[k])); };
  while (i < text.size()) {
    const char c = text[i];
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const size_t start = i;
      while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_')) ++i;
      shadow += text.substr(start, i - start);
    } else if (is_digit(i) || (c == '.' && is_digit(i + 1))) {
      const size_t start = i;
      while (is_digit(i) || (i < text.size() && text[i] == '.')) ++i;
      if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
        size_t k = i + 1;
        if (k < text.size() && (text[k] == '+' || text[k] == '-')) ++k;
        if (is_digit(k)) {
          i = k;
          while (is_digit(i)) ++i;
        }
      }
      const std::string literal = text.substr(start, i - start);
      const double v = std::strtod(literal.c_str(), nullptr);
      if (!std::isfinite(v) || digits_of_literal(literal) > kMaxExprDigits)
        throw UserError(loc, element,
                        "expression '" + shown(text) + "' is too large to evaluate: the number " +
                            shown(literal) + " is out of range",
                        "spec values are numbers of ordinary size: write a number below 1e308");
      // a wildcard, not a symbol: creating symbols would shift the serial numbers (and so
      // the term order) of the symbols the builder creates later
      const std::string name = "sinew_literal_" + std::to_string(literals) + "_";
      const GiNaC::ex sym = GiNaC::wild(static_cast<unsigned>(literals++));
      table[name] = sym;
      values[sym] = v;
      shadow += " " + name + " ";
    } else {
      shadow += c;
      ++i;
    }
  }
  GiNaC::ex parsed;
  try {
    GiNaC::parser reader(table, /*strict=*/true);
    parsed = reader(shadow);
  } catch (const std::exception&) {
    return;  // the real parse reports it
  }
  SizeCheck(text, loc, element, values).walk(parsed);
}

}  // namespace

GiNaC::ex parse_expr(const std::string& text, const ExprScope& scope, const SourceLoc& loc,
                     const std::string& element, const GiNaC::exmap* defaults) {
  if (text.find_first_not_of(" \t") == std::string::npos)
    throw UserError(loc, element, "empty expression",
                    "write a number or an expression such as 0.75*r_c");
  check_nesting(text, loc, element);
  check_size(text, scope, defaults, loc, element);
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
