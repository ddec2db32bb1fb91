// Reads spec values (numbers or expression strings) from YAML nodes into GiNaC expressions
// in the parameter symbols, checking that each one has a finite real value at the defaults.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "compiler/mechanism/expr.h"
#include "compiler/mechanism/mechanism.h"

namespace sinew {

class ValueReader {
 public:
  // `scope` and `defaults` are read at each call, so parameters added later are seen.
  ValueReader(std::string file, const ExprScope& scope, const GiNaC::exmap& defaults)
      : file_(std::move(file)), scope_(scope), defaults_(defaults) {}

  // A YAML number (-> number_ex) or an expression string. `what` names the key ("'mass'").
  GiNaC::ex expr(const YAML::Node& node, const std::string& element, const std::string& what) const;
  // A sequence of exactly n values; vectors are [x, y] in planar models, [x, y, z] in 3D.
  Vec vec(const YAML::Node& node, size_t n, const std::string& element,
          const std::string& what) const;
  // Value of `e` at the defaults (e came from expr(), so it is known to be real).
  double value(const GiNaC::ex& e) const;

 private:
  std::string file_;
  const ExprScope& scope_;
  const GiNaC::exmap& defaults_;
};

}  // namespace sinew
