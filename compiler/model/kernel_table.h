// The kernel table: every kernel the compiler can derive, one entry each, in the order the
// generated model lists them (kernel_table.cpp). An entry says what the kernel is (name,
// doc, unit, shape), when a model has it, which shared intermediates it needs and how it is
// derived from them. A request (BuildOptions::kernels; empty: every kernel the model has)
// derives the kernels asked for from the closure of what they need and nothing else: the
// intermediates live in a DeriveContext (derive_context.h), which computes each on first
// use and refuses one outside that closure.
//
// Adding a kernel: one entry in kernel_table.cpp (and, if it shares work with others, an
// intermediate here and in DeriveContext). The generated model's ABI table carries its
// name, shape, names, unit and doc, and the runtime finds it by name (KernelModel::require).
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <utility>
#include <vector>

#include "compiler/model/symbolic_model.h"

namespace sinew {

class DeriveContext;

// What an entry's derivation returns.
struct KernelValue {
  GiNaC::matrix value;
  std::vector<std::string> rows, cols;  // row and column names (may be empty)
  std::string doc;  // empty: the entry's doc (set where it depends on the model)
};

struct KernelEntry {
  const char* name;  // C identifier, e.g. "potential_hessian"
  const char* doc;   // one line: what it is, with units
  // rows x cols in the sizes of kernel_sizes (e.g. "n x n", "nc*n x n"); checked against
  // every derived value
  const char* shape;
  // the unit of every entry when all coordinates are angles, and otherwise; "" where the
  // entries differ (the doc says it in words)
  const char* unit_rad;
  const char* unit_any;
  bool uses_qd;                           // reads the velocities
  std::vector<const char*> needs;         // intermediates (intermediate_table) it may read
  bool (*present)(const SymbolicModel&);  // whether this model has the kernel
  KernelValue (*derive)(DeriveContext&);
};

// The shared quantities several kernels read, and what each needs in turn.
struct IntermediateEntry {
  const char* name;  // the DeriveContext accessor of the same name
  std::vector<const char*> needs;
};

const std::vector<KernelEntry>& kernel_table();
const std::vector<IntermediateEntry>& intermediate_table();

// The sizes a shape rule may name, for model m: n (coordinates), np (kernel parameters),
// nc (cables), d (2 or 3), r (rotation axes: 1 or 3), nj (bodies but the ground), npt
// (points), npu (pulleys), ns (cable segments), nw (wrapped pulleys), nm (motors), nl (loop
// rows), nk (contacts), na (actuated coordinates), nf / nx (free / prescribed coordinates),
// nr (unactuated coordinates).
std::vector<std::pair<std::string, int>> kernel_sizes(const SymbolicModel& m);

// rows, cols of a shape rule ("nc*n x n") with these sizes; internal error on a bad rule
std::pair<int, int> evaluate_shape(const std::string& rule,
                                   const std::vector<std::pair<std::string, int>>& sizes);

// The entries a request derives, in table order: those m has, restricted to `request` (empty:
// all). UserError naming the kernel for a name the model has no kernel of.
std::vector<const KernelEntry*> requested_entries(const SymbolicModel& m,
                                                  const std::vector<std::string>& request);

// The intermediates these entries may compute: what they need, transitively.
std::vector<std::string> needs_closure(const std::vector<const KernelEntry*>& entries);

}  // namespace sinew
