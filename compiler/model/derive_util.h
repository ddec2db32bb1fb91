// Helpers shared by the derivations (kernel_table.cpp, derive_*.cpp). Internal to
// compiler/model.
#pragma once

#include <string>
#include <vector>

#include "compiler/model/symbolic_model.h"

namespace sinew {

GiNaC::matrix column(const std::vector<GiNaC::ex>& v);

// df/dq_i for each symbol, in order
std::vector<GiNaC::ex> gradient(const GiNaC::ex& f, const std::vector<GiNaC::symbol>& q);

// d v / d x: rows = v.size(), cols = x.size()
GiNaC::matrix jacobian(const std::vector<GiNaC::ex>& v, const std::vector<GiNaC::symbol>& x);

// d f/dt along the motion without the qdd terms: sum_k df/dq_k qd_k (f may contain qd)
GiNaC::ex time_derivative(const GiNaC::ex& f, const SymbolicModel& m);

// a . qd for each row a of the matrix (rows x 1 expressions)
std::vector<GiNaC::ex> times_qd(const GiNaC::matrix& a, const SymbolicModel& m);

// axis names of world vectors: {"x", "y"} or {"x", "y", "z"}
std::vector<std::string> axis_names(int dim);

// The rows of the loop constraints: <loop>/x, <loop>/y (, <loop>/z), then <loop>/theta
// (planar) or <loop>/rx, ry, rz (spatial) for a loop that also closes the orientation
// (derive_constraints.cpp). Also the ABI's loop-row names, with or without the kernels.
std::vector<std::string> loop_row_names(const Mechanism& mech);

}  // namespace sinew
