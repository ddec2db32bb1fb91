// Checked evaluation: the numerical domain errors of a compiled model reported as errors that
// name the kernel, the output entry, the element behind it and the configuration.
//
// Generated kernels do no checks (no exceptions, no branches): outside the domain of the
// model they return NaN or Inf. A cable whose geometry becomes infeasible (an attachment
// inside a pulley, two overlapping pulleys: sqrt of a negative number in the tangent length),
// a division by a vanishing distance, a mass matrix that is not positive definite, a loop
// closure at a dead point. The functions here evaluate through the same kernels and turn
// those cases into a DomainError:
//
//   model 'quail_leg': kernel 'cable_lengths' entry [long] is NaN: cable 'long' has no
//   geometry here (segment long/1, between path elements 2 and 3, is not finite: a point
//   inside a pulley or two overlapping pulleys)
//     at q = (q1 = 0, q2 = 2.9, q3 = 0, q4 = 0), p = (r_d = 0.0047, F_long = 0)
//
// Row and column names are not in the kernel table (sinew_abi.h); they come from the
// KernelSet (compiler) or the JSON sidecar (ModelLabels::from_json). Without them entries are
// named by index and cables as "cable 0".
#pragma once

#include <Eigen/Dense>

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/dynamics/assembly.h"
#include "runtime/dynamics/dynamic_model.h"
#include "runtime/dynamics/forward_dynamics.h"
#include "runtime/kernel_model.h"

namespace sinew {

// The names of a kernel's rows and columns; either may be empty (unnamed).
struct KernelLabels {
  std::vector<std::string> rows, cols;
};

struct ModelLabels {
  std::map<std::string, KernelLabels> kernels;  // by kernel name
  std::vector<std::string> cables;              // rows of cable_lengths, spec order

  // From a generated model's <model>.json: kernels[].row_names / col_names, meta.cables.
  static ModelLabels from_json(const nlohmann::json& sidecar);
  const KernelLabels* find(const std::string& kernel) const;
};

// A numerical domain error at one configuration. what() is the full message (first line:
// what and where; second line: "  at q = (...), p = (...)").
class DomainError : public std::runtime_error {
 public:
  struct Info {
    std::string model;
    std::string kernel;   // empty for errors that are not about one kernel entry
    int row = -1, col = -1;
    std::string entry;    // "[long]", "[q1][q2]", "[3]"; empty when not an entry
    double value = 0;     // the offending value (NaN, Inf, the smallest eigenvalue ...)
    std::string element;  // "cable 'long'", "loop closure", "mass matrix"; may be empty
    std::string problem;  // the first line without the configuration
    std::vector<std::string> q_names, p_names;
    std::vector<double> q, qd, p;  // qd empty for static kernels
  };
  explicit DomainError(Info info);
  const Info& info() const { return info_; }

 private:
  Info info_;
};

// "(q1 = 0.1, q2 = -0.3)": names and values, 10 significant digits.
std::string describe_values(const std::vector<std::string>& names, const double* values, int n);

// Evaluates kernel k into out (shape(k).size() doubles, row-major) and throws DomainError when
// an entry is NaN or Inf, or when the backend itself throws (the interpreted backend reports
// complex values that way). When the entry is about a cable, or any kernel fails while one of
// the model's cables has no geometry at q (found from the cable_segments and cable_lengths
// kernels), the error names that cable. A kernel about the cables (cable_*, potential*,
// static_residual*, bias*) is also an error when its value is finite but a cable has no
// geometry at q: a moment arm or a curvature can be finite there, and meaningless.
// qd may be null for static kernels.
void eval_checked(const KernelModel& m, int k, const double* q, const double* qd, const double* p,
                  double* out, const ModelLabels* labels = nullptr);

// The same with Eigen types; returns the rows x cols matrix. qd may be empty (null qd).
Eigen::MatrixXd eval_checked(const KernelModel& m, const std::string& kernel,
                             const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                             const Eigen::VectorXd& p, const ModelLabels* labels = nullptr);

// A KernelModel whose every evaluation is checked (eval_checked). For analyses at given
// configurations (an eval, a stability verdict); a solver that must be able to step into an
// infeasible region and back (line searches) should see the unchecked model, which returns
// NaN and lets the solver's own non-finite handling reject the step.
class CheckedKernelModel : public ForwardingKernelModel {
 public:
  CheckedKernelModel(std::shared_ptr<const KernelModel> inner, ModelLabels labels = {});

  void eval(int k, const double* q, const double* qd, const double* p,
            double* out) const override {
    eval_checked(inner(), k, q, qd, p, out, &labels_);
  }
  std::string backend() const override { return inner().backend() + ", checked"; }
  const ModelLabels& labels() const { return labels_; }

 private:
  ModelLabels labels_;
};

// mass_matrix at (q, p), checked for finite entries and for positive definiteness (Cholesky):
// a DomainError (element "mass matrix") gives the smallest eigenvalue and the coordinate
// its eigenvector is largest on (a body without mass or inertia on that coordinate).
Eigen::MatrixXd checked_mass_matrix(const DynamicModel& model, const Eigen::VectorXd& q,
                                    const Eigen::VectorXd& p, const ModelLabels* labels = nullptr);

// forward_dynamics with every kernel it reads checked first (mass matrix as above, bias,
// constraint and contact kernels) and its result checked: a DomainError instead of NaN
// accelerations or forward_dynamics' bare "not positive definite".
ForwardDynamics checked_forward_dynamics(const DynamicModel& model, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& qd, const Eigen::VectorXd& tau,
                                         const Eigen::VectorXd& p, const ContactSet& contacts = {},
                                         const DynamicsOptions& options = {},
                                         const ModelLabels* labels = nullptr);

// assemble(), with a failure as a DomainError (element "loop closure"): a closure that does
// not converge (the worst row, residual and iterations), or, unless allow_singular, one that
// converges at a singular point (the rank of dPhi/dq_dependent). The configuration is where
// the solve stopped.
AssemblyResult checked_assemble(const DynamicModel& model, const Eigen::VectorXd& q0,
                                const Eigen::VectorXd& p, const std::vector<int>& independent,
                                const ContactSet& on_ground = {},
                                const AssemblyOptions& options = {}, bool allow_singular = false);

}  // namespace sinew
