// Spec expressions: the strings such as "0.75*r_c" or "sqrt(a^2+b^2)" that a spec may write
// wherever it expects a number. They are parsed by GiNaC's own parser (strict mode, so an
// unknown name is an error, never a silently created symbol) against the parameter symbols
// defined so far.
#pragma once

#include <ginac/ginac.h>

#include <set>
#include <string>

#include "compiler/diagnostics.h"

namespace sinew {

// The names an expression may use at one point of the spec.
struct ExprScope {
  GiNaC::symtab symbols;               // defined parameters (+ "pi" -> GiNaC::Pi)
  std::set<std::string> later_params;  // declared further down: "used before it is defined"
  std::set<std::string> coordinates;   // joint names: not allowed in spec values

  ExprScope();  // starts with "pi" only
};

// Names GiNaC's parser reserves or that ExprScope predefines; a parameter may not take them.
bool is_reserved_name(const std::string& name);

// Parses `text` in `scope`. Throws UserError at `loc` for `element` on a syntax error, an
// unknown name (named in the message), or an expression GiNaC cannot evaluate (e.g. 1/0).
//
// GiNaC's parser recurses per nesting level and evaluates exact numbers as it parses, so
// before it runs, an expression is refused (UserError) when it is nested more than
// kMaxExprNesting levels (brackets or unary signs: the parser would overflow the stack) or
// would make exact numbers too large to compute: a power with an exponent beyond
// kMaxExprExponent in size, a magnitude beyond 10^kMaxExprDigits anywhere in it, a factorial
// or binomial of more than kMaxExprExponent. `defaults` (parameter symbol -> value) gives
// the parameters' sizes for that check; without it parameters count as 1.
inline constexpr int kMaxExprNesting = 64;
inline constexpr double kMaxExprExponent = 1024;
inline constexpr double kMaxExprDigits = 10000;
GiNaC::ex parse_expr(const std::string& text, const ExprScope& scope, const SourceLoc& loc,
                     const std::string& element, const GiNaC::exmap* defaults = nullptr);

// A spec number as an exact GiNaC rational: the shortest decimal that reads back as `v`
// (0.029 -> 29/1000, integers exactly). Derivations then run in exact arithmetic: their
// results cannot depend on the order GiNaC keeps terms in (which follows hashes seeded
// with addresses, so it changes from process to process), and the generated code is the
// same in every run. A float coefficient would be summed in that order and come out with
// other last bits, or as 1e-17 instead of an exact cancellation.
GiNaC::ex number_ex(double v);

// `e` with every inexact real number replaced by number_ex of its value.
GiNaC::ex exact_numbers(const GiNaC::ex& e);

// The real value of `e` after substituting `values` and evaluating numerically. Returns
// false when the result is not a finite real number (a symbol is left, or it is complex).
bool real_value(const GiNaC::ex& e, const GiNaC::exmap& values, double* out);

}  // namespace sinew
