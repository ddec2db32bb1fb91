// Helpers shared by the derive_*.cpp files (static kernels, dynamics, constraints).
// Internal to compiler/model.
#pragma once

#include <string>
#include <vector>

#include "compiler/model/kernel_set.h"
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

// The unit of every entry of the kernel called name (the doc says it in words); "" where
// entries differ. all_rad: every coordinate is an angle (columns per unit q are per rad).
std::string kernel_unit(const std::string& name, bool all_rad);

// Records a kernel (unless BuildOptions::kernels leaves it out), its unit from kernel_unit.
void add_kernel(KernelSet& ks, std::string name, std::string doc, GiNaC::matrix value,
                std::vector<std::string> rows = {}, std::vector<std::string> cols = {},
                bool uses_qd = false);

// Mass matrix, kinetic energy, gravity, bias, Coriolis matrix, CoM velocity and bias,
// angular momentum (derive_dynamics.cpp). Needs m.dynamics.
void derive_dynamics(const SymbolicModel& m, KernelSet& ks);

// Reduced kernels of prescribed (rheonomic) coordinates from the Lagrangian M and h
// (derive_prescribed.cpp); called by derive_dynamics when the mechanism has any.
void derive_prescribed(const SymbolicModel& m, KernelSet& ks, const GiNaC::matrix& mm,
                       const std::vector<GiNaC::ex>& h);

// Linear motors: lengths, lever arms, their parameter derivatives (derive_motors.cpp);
// nothing without motors.
void derive_motors(const SymbolicModel& m, KernelSet& ks);

// Loop constraints, contacts, actuation matrix (derive_constraints.cpp); each only when
// the mechanism has loops, contacts, actuated coordinates.
void derive_constraints(const SymbolicModel& m, KernelSet& ks);

}  // namespace sinew
