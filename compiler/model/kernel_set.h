// KernelSet: the named outputs the analyses need, as GiNaC expressions of the kernel inputs.
// Produced by derive (compiler/model/derive.*), consumed by code generation
// (compiler/codegen/*) and by the interpreted evaluator. Nothing here knows about cables
// or joints any more: it is a flat list of matrices of expressions.
//
// Every kernel has the same calling convention (CasADi-style fixed signature):
//   void kernel(const double* q, const double* qd, const double* p, double* out);
// q:  nq generalized coordinates (rad or m), qd: nq velocities (may be null when unused),
// p:  np kernel parameters (the spec's symbolic parameters, then derived inputs such as the
//     tensions of inextensible cables), out: rows*cols doubles, row-major.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <utility>
#include <vector>

#include "runtime/model_description.h"

namespace sinew {

struct KernelInputs {
  std::vector<GiNaC::symbol> q, qd, p;
  std::vector<std::string> q_names, p_names;
  std::vector<std::string> q_units, p_units;
  std::vector<double> p_defaults;  // numeric default of each p
};

struct Kernel {
  std::string name;                    // C identifier, e.g. "potential_hessian"
  std::string doc;                     // one line: what it is, with units
  std::string unit;                    // of every entry; empty when they differ (kernel_table.h)
  GiNaC::matrix value;                 // rows x cols
  std::vector<std::string> row_names;  // optional, size rows (e.g. cable names)
  std::vector<std::string> col_names;  // optional, size cols (e.g. coordinate names)
  bool uses_qd = false;
  int rows() const { return static_cast<int>(value.rows()); }
  int cols() const { return static_cast<int>(value.cols()); }
};

struct KernelSet {
  std::string model;   // C identifier of the model (spec `model:`)
  std::string source;  // spec file name (as given, for the header comment)
  KernelInputs in;
  // the model-wide part of what the generated model says about itself (spec hash, cables,
  // contacts, loop rows, ...; kernels stays empty: they are the list below)
  ModelDescription desc;
  std::vector<Kernel> kernels;  // emitted in this order
  // Intermediate values of the recursive derivations (compiler/model/recursive_dynamics.h),
  // "let" bindings in definition order: temporaries[i].first is a symbol that kernel values
  // and later definitions may contain, temporaries[i].second its value, a function of the
  // inputs and of earlier temporaries only. They keep recursive expressions small (a
  // composite inertia is a few symbols, not the expanded subtree) and let GiNaC traverse
  // them in linear time. Lowering and the interpreter expand them; a kernel value that
  // contains one must not be differentiated with GiNaC (diff would treat it as a constant):
  // derive what needs derivatives from the un-recursive expressions.
  std::vector<std::pair<GiNaC::symbol, GiNaC::ex>> temporaries;
  // free-form metadata copied into the JSON sidecar (cable names, kinds, ...): key -> list
  std::vector<std::pair<std::string, std::vector<std::string>>> meta;

  const Kernel* find(const std::string& name) const {
    for (const auto& k : kernels)
      if (k.name == name) return &k;
    return nullptr;
  }
};

}  // namespace sinew
