#include "compiler/spec/value_reader.h"

#include <cmath>
#include <cstdlib>

#include "compiler/spec/spec_doc.h"

namespace sinew {

// A plain decimal number such as 0.0329 or -2e3; inf/nan fall through to the expression
// parser, which rejects them as unknown names.
static bool as_number(const std::string& text, double* out) {
  if (text.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

GiNaC::ex ValueReader::expr(const YAML::Node& node, const std::string& element,
                            const std::string& what) const {
  const SourceLoc loc = loc_of(node, file_);
  if (!node.IsScalar() || node.Scalar().empty())
    throw UserError(loc, element,
                    what + " must be a number or an expression, found " + describe(node),
                    "write a number (0.02) or an expression of parameters ('0.75*r_c')");
  double number = 0;
  if (as_number(node.Scalar(), &number)) return number_ex(number);
  const GiNaC::ex e = parse_expr(node.Scalar(), scope_, loc, element, &defaults_);
  double v = 0;
  if (!real_value(e, defaults_, &v))
    throw UserError(loc, element,
                    what + " '" + node.Scalar() +
                        "' is not a finite real number at the parameter "
                        "defaults",
                    "check for square roots of negative numbers, divisions by zero and 'I'");
  return e;
}

Vec ValueReader::vec(const YAML::Node& node, size_t n, const std::string& element,
                     const std::string& what) const {
  const std::string shape = n == 2 ? "[x, y]" : "[x, y, z]";
  const std::string why = n == 2 ? "the model is planar, vectors are [x, y]"
                                 : "the model is spatial (planar: false), vectors are [x, y, z]";
  if (!node.IsSequence())
    throw UserError(loc_of(node, file_), element,
                    what + " must be a vector " + shape + ", found " + describe(node), why);
  if (node.size() != n)
    throw UserError(
        loc_of(node, file_), element,
        what + " must have " + std::to_string(n) + " entries, found " + std::to_string(node.size()),
        why);
  Vec v;
  for (const auto& item : node) v.push_back(expr(item, element, what));
  return v;
}

double ValueReader::value(const GiNaC::ex& e) const {
  double v = 0;
  SINEW_ASSERT(real_value(e, defaults_, &v), "spec value lost its numeric value");
  return v;
}

}  // namespace sinew
