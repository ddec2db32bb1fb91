#include "compiler/mechanism/mechanism.h"

#include <sstream>
#include <stdexcept>

#include "compiler/mechanism/expr.h"

namespace sinew {

double Mechanism::value_of(const GiNaC::ex& e) const {
  GiNaC::exmap values;
  for (const Parameter& p : params) values[p.sym] = GiNaC::numeric(p.value);
  double v = 0;
  if (!real_value(e, values, &v)) {
    std::ostringstream s;
    s << "value_of: " << e << " is not a finite real number at the parameter defaults";
    throw std::runtime_error(s.str());
  }
  return v;
}

GiNaC::exmap Mechanism::folding_map() const {
  // definitions only use earlier parameters, so one pass in spec order folds fully
  GiNaC::exmap fold;
  for (const Parameter& p : params)
    if (!p.symbolic) fold[p.sym] = p.definition.subs(fold);
  return fold;
}

int Mechanism::find_body(const std::string& name) const {
  for (const Body& b : bodies)
    if (b.name == name) return b.id;
  return -1;
}

int Mechanism::find_pulley(const std::string& name) const {
  for (size_t i = 0; i < pulleys.size(); ++i)
    if (pulleys[i].name == name) return static_cast<int>(i);
  return -1;
}

int Mechanism::find_param(const std::string& name) const {
  for (size_t i = 0; i < params.size(); ++i)
    if (params[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace sinew
