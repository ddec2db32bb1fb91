// What `sinew equilibrium`, `sinew stability` and `sinew sweep` share: a spec opened as a
// StaticModel (runtime/analysis/static_model.h) with --set applied, and the options they
// have in common (configurations, held cable lengths, cable stiffnesses) parsed into the
// runtime's inputs. Errors are UserErrors naming the option; notes go to stderr.
#pragma once

#include <Eigen/Dense>
#include <iosfwd>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "compiler/cli/session.h"
#include "runtime/analysis/equilibrium.h"
#include "runtime/analysis/joint_ranges.h"
#include "runtime/analysis/static_model.h"

namespace sinew::cli {

struct StaticSession {
  Session session;  // the spec and its kernel model
  std::unique_ptr<StaticModel> statics;  // for the solvers: NaN where the model has no value
  // The same model evaluated through the checked kernels (runtime/checked_eval.h), for what a
  // command reports at a given configuration (a stability verdict): a NaN or Inf entry is a
  // DomainError naming the kernel, the element (the cable) and q, never a printed number.
  std::shared_ptr<const CheckedKernelModel> checked_kernels;
  std::unique_ptr<StaticModel> checked;
  Eigen::VectorXd p;                  // np kernel parameters, --set applied
  Eigen::VectorXd reference_q;        // nq, the spec's reference_q (zeros when not given)
  std::map<std::string, double> set;  // the --set assignments as given
  JointRanges ranges;                 // the joints' 'range' per coordinate (+-inf: none)

  const Mechanism& mech() const { return *session.mech; }
  const KernelModel& kernels() const { return *session.model; }
  const std::vector<std::string>& q_names() const { return session.model->q_names(); }
  // "q1, q2, q3, q4" for messages.
  std::string q_list() const;
};

// Opens the spec (JIT-compiled kernels, cached) with the --set assignments ("name=value").
// The support interval follows --set values of symbolic parameters: StaticModel::support(p)
// evaluates the model's support_interval kernel at the session's p.
StaticSession open_static_session(const std::string& path, const std::vector<std::string>& set);
// The same from a spec already opened (open_session) with the assignments `set`: the Python
// module's model, whose kernels it shares. UserError naming `path` when the model has no
// static analyses (a spatial spec).
StaticSession static_session(Session session, const std::map<std::string, double>& set,
                             const std::string& path);

// nq comma-separated numbers for `flag` (--q, --guess); UserError naming the coordinates
// when the count is wrong.
Eigen::VectorXd parse_configuration(const StaticSession& s, const std::string& text,
                                    const std::string& flag);

// Spec index of the cable called `name`; UserError for `option` listing the known cables.
int find_cable(const StaticSession& s, const std::string& name, const std::string& option);

// The held length (m) of every inextensible cable, in the order of
// StaticModel::inextensible_cables(): from `lengths` ("--cable NAME=LENGTH"), else the
// length at the spec's reference_q, which is said on `notes`. `skip`: a cable index whose
// length another option sets (a swept cable), left at its reference length silently.
// UserError for an unknown or elastic cable.
Eigen::VectorXd held_lengths(const StaticSession& s, const std::vector<std::string>& lengths,
                             std::ostream& notes, int skip = -1);

// --stiffness CABLE=K (N/m) -> cable index -> K, for inextensible cables only (an elastic
// cable's stiffness is a spec parameter, changed with --set). UserError otherwise.
std::map<int, double> parse_stiffnesses(const StaticSession& s,
                                        const std::vector<std::string>& items);

// sum_i K_i J_i^T J_i (nq x nq, N m / rad^2) over the given cables at (q, p): the stiffness
// a cable of axial stiffness K_i adds to the equilibrium stiffness.
Eigen::MatrixXd cable_stiffness(const StaticSession& s, const std::map<int, double>& stiffness,
                                const Eigen::VectorXd& q, const Eigen::VectorXd& p);

// Initial tensions of the inextensible cables (N) for a solve from q0: the least-squares
// solution of potential_gradient + J_inext^T F = 0 at q0, so the first Newton step starts
// with forces of the right size instead of 0.
Eigen::VectorXd tension_guess(const StaticSession& s, const Eigen::VectorXd& q0,
                              const Eigen::VectorXd& p);

// What every analysis says about a configuration it reports: the angles wrapped for
// reading (wrap_for_report; q_solver keeps the solver's values when they differ), a
// coordinate outside its range makes the result invalid (outside_range, message), an angle
// more than a full turn from `start` and a wrap on its lift-off switch are warnings.
void review_equilibrium(const StaticSession& s, const Eigen::VectorXd& start,
                        EquilibriumResult& r);

// The equilibrium as JSON: result_json's shape plus "coordinates" (names of q). When the
// solve did not converge, "q" is null and the last iterate is under "last_iterate".
nlohmann::json equilibrium_json(const StaticSession& s, const EquilibriumResult& r);

}  // namespace sinew::cli
