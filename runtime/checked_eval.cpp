#include "runtime/checked_eval.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace sinew {

namespace {

std::string number_text(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "+Inf" : "-Inf";
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::string label(const std::vector<std::string>& names, int i) {
  return i >= 0 && i < static_cast<int>(names.size()) ? names[i] : std::to_string(i);
}

// "[long]", "[q1][q2]", "" for a 1x1 kernel without names
std::string entry_name(const KernelShape& sh, const KernelLabels* kl, int row, int col) {
  static const KernelLabels none;
  const KernelLabels& l = kl ? *kl : none;
  std::string s;
  if (sh.rows > 1 || !l.rows.empty()) s += "[" + label(l.rows, row) + "]";
  if (sh.cols > 1 || !l.cols.empty()) s += "[" + label(l.cols, col) + "]";
  return s;
}

DomainError::Info base_info(const KernelModel& m, const double* q, const double* qd,
                            const double* p) {
  DomainError::Info info;
  info.model = m.name();
  info.q_names = m.q_names();
  info.p_names = m.p_names();
  info.q.assign(q, q + m.nq());
  if (qd) info.qd.assign(qd, qd + m.nq());
  info.p.assign(p, p + m.np());
  return info;
}

// The cable whose geometry fails at (q, p), from the drawing kernel cable_segments (rows
// "<cable>/<segment>") or, without it, from cable_lengths. Empty when every cable is fine.
struct CableFailure {
  std::string cable;    // name, or "0" without labels
  std::string segment;  // "long/1" or "" when unknown
  int segment_index = -1;
};

// A backend that throws instead of returning NaN (the interpreted one: "... entry [r][c] is
// not a real number: ...") names the entry in its message; -1 when it does not.
int entry_from_message(const std::string& msg, const KernelShape& sh) {
  const auto at = msg.find("entry [");
  if (at == std::string::npos) return -1;
  int r = -1, c = -1;
  if (std::sscanf(msg.c_str() + at, "entry [%d][%d]", &r, &c) != 2) return -1;
  if (r < 0 || r >= sh.rows || c < 0 || c >= sh.cols) return -1;
  return r * sh.cols + c;
}

std::string prefix(const std::string& row_label) { return row_label.substr(0, row_label.find('/')); }

CableFailure failing_cable(const KernelModel& m, const double* q, const double* p,
                           const ModelLabels* labels) {
  CableFailure f;
  for (const char* kernel : {"cable_segments", "cable_lengths"}) {
    const int k = m.find(kernel);
    const KernelLabels* kl = labels ? labels->find(kernel) : nullptr;
    // segment rows cannot be told apart without their names: use the lengths then
    if (k < 0 || (std::string(kernel) == "cable_segments" && (!kl || kl->rows.empty()))) continue;
    const KernelShape sh = m.shape(k);
    std::vector<double> out(sh.size(), 0.0);
    bool threw = false;
    int failed_row = -1;
    try {
      m.eval(k, q, nullptr, p, out.data());
    } catch (const std::exception& e) {
      threw = true;  // the interpreted backend throws for complex values and names the entry
      const int entry = entry_from_message(e.what(), sh);
      failed_row = entry >= 0 ? entry / sh.cols : sh.rows == 1 ? 0 : -1;
    }
    for (int r = 0; r < sh.rows; ++r) {
      if (threw && failed_row >= 0 && r != failed_row) continue;
      bool bad = threw && r == failed_row;
      for (int c = 0; c < sh.cols; ++c) bad = bad || !std::isfinite(out[r * sh.cols + c]);
      if (!bad) continue;
      const std::string row = kl ? label(kl->rows, r) : std::to_string(r);
      if (std::string(kernel) == "cable_segments") {
        f.cable = prefix(row);
        f.segment = row;
        const auto slash = row.find('/');
        if (slash != std::string::npos) f.segment_index = std::atoi(row.c_str() + slash + 1);
      } else {
        f.cable = labels && r < static_cast<int>(labels->cables.size()) ? labels->cables[r] : row;
      }
      return f;
    }
    if (!threw) return f;  // the kernel is finite everywhere: no cable fails here
  }
  return f;
}

std::string cable_problem(const CableFailure& f) {
  std::string s = "cable '" + f.cable + "' has no geometry here";
  if (f.segment_index >= 0)
    s += " (segment " + f.segment + ", between path elements " +
         std::to_string(f.segment_index + 1) + " and " + std::to_string(f.segment_index + 2) +
         ", is not finite: a point inside a pulley or two overlapping pulleys)";
  else
    s += " (its length is not finite: a point inside a pulley or two overlapping pulleys)";
  return s;
}

bool is_cable_kernel(const std::string& kernel) {
  return kernel == "cable_lengths" || kernel == "cable_length_jacobian" ||
         kernel == "cable_length_hessian" || kernel == "cable_tensions" ||
         kernel == "cable_segments" || kernel == "cable_length_dp";
}

// Kernels whose values are about the cables' geometry, directly or through the elastic
// cables' energy. Their derivatives can be finite where the geometry does not exist (a
// moment arm is a perpendicular distance and needs no tangent length), so a finite value of
// one of them is only accepted when every cable has a geometry at q.
bool depends_on_cables(const std::string& kernel) {
  return is_cable_kernel(kernel) || kernel.rfind("potential", 0) == 0 ||
         kernel.rfind("static_residual", 0) == 0 || kernel.rfind("bias", 0) == 0;
}

}  // namespace

ModelLabels ModelLabels::from_json(const nlohmann::json& j) {
  ModelLabels l;
  if (j.contains("kernels"))
    for (const auto& k : j.at("kernels")) {
      KernelLabels kl;
      if (k.contains("row_names")) kl.rows = k.at("row_names").get<std::vector<std::string>>();
      if (k.contains("col_names")) kl.cols = k.at("col_names").get<std::vector<std::string>>();
      l.kernels[k.at("name").get<std::string>()] = std::move(kl);
    }
  if (j.contains("meta") && j.at("meta").contains("cables"))
    l.cables = j.at("meta").at("cables").get<std::vector<std::string>>();
  return l;
}

const KernelLabels* ModelLabels::find(const std::string& kernel) const {
  const auto it = kernels.find(kernel);
  return it == kernels.end() ? nullptr : &it->second;
}

std::string describe_values(const std::vector<std::string>& names, const double* values, int n) {
  std::string s = "(";
  for (int i = 0; i < n; ++i)
    s += (i ? ", " : "") + label(names, i) + " = " + number_text(values[i]);
  return s + ")";
}

static std::string message_of(const DomainError::Info& i) {
  std::string s = i.problem + "\n  at q = " +
                  describe_values(i.q_names, i.q.data(), static_cast<int>(i.q.size()));
  if (!i.qd.empty())
    s += ", qd = " + describe_values(i.q_names, i.qd.data(), static_cast<int>(i.qd.size()));
  return s + ", p = " + describe_values(i.p_names, i.p.data(), static_cast<int>(i.p.size()));
}

DomainError::DomainError(Info info) : std::runtime_error(message_of(info)), info_(std::move(info)) {}

void eval_checked(const KernelModel& m, int k, const double* q, const double* qd, const double* p,
                  double* out, const ModelLabels* labels) {
  const KernelShape sh = m.shape(k);
  std::string backend_error;
  try {
    m.eval(k, q, qd, p, out);
  } catch (const std::exception& e) {
    backend_error = e.what();
  }
  int bad = -1;
  CableFailure cable;
  if (backend_error.empty()) {
    for (int i = 0; i < sh.size() && bad < 0; ++i)
      if (!std::isfinite(out[i])) bad = i;
    if (bad < 0) {
      if (depends_on_cables(m.kernel_name(k)) && m.find("cable_lengths") >= 0)
        cable = failing_cable(m, q, p, labels);
      if (cable.cable.empty()) return;
    }
  }
  DomainError::Info info = base_info(m, q, qd, p);
  info.kernel = m.kernel_name(k);
  const KernelLabels* kl = labels ? labels->find(info.kernel) : nullptr;
  std::string what = "model '" + info.model + "': kernel '" + info.kernel + "'";
  if (!cable.cable.empty()) {
    // finite, but of a geometry that is not there
    info.value = NAN;
    info.element = "cable '" + cable.cable + "'";
    info.problem = what + " has no value: " + cable_problem(cable);
    throw DomainError(std::move(info));
  }
  if (bad >= 0) {
    info.row = bad / sh.cols;
    info.col = bad % sh.cols;
    info.entry = entry_name(sh, kl, info.row, info.col);
    info.value = out[bad];
    what += (info.entry.empty() ? "" : " entry " + info.entry) + " is " + number_text(info.value);
  } else {
    info.value = NAN;
    const int entry = entry_from_message(backend_error, sh);
    if (entry >= 0) {
      info.row = entry / sh.cols;
      info.col = entry % sh.cols;
      info.entry = entry_name(sh, kl, info.row, info.col);
    }
    what += " cannot be evaluated" + (info.entry.empty() ? "" : " at entry " + info.entry) +
            ": " + backend_error;
  }
  // which cable: the entry's own row when the kernel is about cables, else any cable that
  // has no geometry at this configuration (its NaN spreads into energies and residuals)
  if (is_cable_kernel(info.kernel) && info.row >= 0 && info.kernel != "cable_segments" &&
      info.kernel != "cable_length_dp") {
    const std::string row = kl ? prefix(label(kl->rows, info.row)) : "";
    // is the cable's geometry itself at fault, or only this derivative?
    cable = failing_cable(m, q, p, labels);
    if (cable.cable.empty() && !row.empty()) info.element = "cable '" + row + "'";
  } else if (info.kernel == "cable_segments" && info.row >= 0 && kl && !kl->rows.empty()) {
    const std::string row = label(kl->rows, info.row);
    cable.cable = prefix(row);
    cable.segment = row;
    const auto slash = row.find('/');
    if (slash != std::string::npos) cable.segment_index = std::atoi(row.c_str() + slash + 1);
  } else {
    cable = failing_cable(m, q, p, labels);
  }
  if (!cable.cable.empty()) {
    info.element = "cable '" + cable.cable + "'";
    what += ": " + cable_problem(cable);
  } else if (!info.element.empty()) {
    what += " (" + info.element + ")";
  }
  info.problem = what;
  throw DomainError(std::move(info));
}

Eigen::MatrixXd eval_checked(const KernelModel& m, const std::string& kernel,
                             const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                             const Eigen::VectorXd& p, const ModelLabels* labels) {
  const int k = m.require(kernel);
  if (q.size() != m.nq() || p.size() != m.np() || (qd.size() != 0 && qd.size() != m.nq()))
    throw std::invalid_argument("eval_checked: model '" + m.name() + "' kernel '" + kernel +
                                "' takes nq = " + std::to_string(m.nq()) + " and np = " +
                                std::to_string(m.np()) + " values");
  const KernelShape sh = m.shape(k);
  std::vector<double> out(sh.size());
  eval_checked(m, k, q.data(), qd.size() ? qd.data() : nullptr, p.data(), out.data(), labels);
  Eigen::MatrixXd r(sh.rows, sh.cols);
  for (int i = 0; i < sh.rows; ++i)
    for (int j = 0; j < sh.cols; ++j) r(i, j) = out[i * sh.cols + j];
  return r;
}

CheckedKernelModel::CheckedKernelModel(std::shared_ptr<const KernelModel> inner, ModelLabels labels)
    : ForwardingKernelModel(std::move(inner)), labels_(std::move(labels)) {}

namespace {

[[noreturn]] void dynamics_error(const KernelModel& m, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd* qd, const Eigen::VectorXd& p,
                                 std::string element, std::string problem, double value) {
  DomainError::Info info = base_info(m, q.data(), qd ? qd->data() : nullptr, p.data());
  info.element = std::move(element);
  info.problem = "model '" + m.name() + "': " + problem;
  info.value = value;
  throw DomainError(std::move(info));
}

}  // namespace

Eigen::MatrixXd checked_mass_matrix(const DynamicModel& model, const Eigen::VectorXd& q,
                                    const Eigen::VectorXd& p, const ModelLabels* labels) {
  const KernelModel& km = model.kernels();
  const Eigen::MatrixXd M = eval_checked(km, "mass_matrix", q, Eigen::VectorXd(), p, labels);
  Eigen::LLT<Eigen::MatrixXd> llt(M);
  if (llt.info() == Eigen::Success) return M;
  const Eigen::MatrixXd S = 0.5 * (M + M.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(S);
  const double lambda = eig.eigenvalues()[0];
  int worst = 0;
  eig.eigenvectors().col(0).cwiseAbs().maxCoeff(&worst);
  const std::string coord = label(km.q_names(), worst);
  dynamics_error(km, q, nullptr, p, "mass matrix",
                 "the mass matrix is not positive definite: smallest eigenvalue " +
                     number_text(lambda) + ", its eigenvector largest on coordinate '" + coord +
                     "' (a coordinate that moves no mass or inertia, or a negative inertia)",
                 lambda);
}

ForwardDynamics checked_forward_dynamics(const DynamicModel& model, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& qd, const Eigen::VectorXd& tau,
                                         const Eigen::VectorXd& p, const ContactSet& contacts,
                                         const DynamicsOptions& options,
                                         const ModelLabels* labels) {
  const KernelModel& km = model.kernels();
  checked_mass_matrix(model, q, p, labels);
  eval_checked(km, "bias", q, qd, p, labels);
  if (model.nloop_rows() > 0) {
    eval_checked(km, "constraint_jacobian", q, Eigen::VectorXd(), p, labels);
    eval_checked(km, "constraint_bias", q, qd, p, labels);
  }
  if (!contacts.active.empty()) {
    eval_checked(km, "contact_jacobian", q, Eigen::VectorXd(), p, labels);
    eval_checked(km, "contact_bias", q, qd, p, labels);
  }
  ForwardDynamics fd;
  try {
    fd = forward_dynamics(model, q, qd, tau, p, contacts, options);
  } catch (const std::runtime_error& e) {
    dynamics_error(km, q, &qd, p, "mass matrix", std::string("forward dynamics: ") + e.what(),
                   NAN);
  }
  if (!fd.qdd.allFinite() || !fd.loop_forces.allFinite()) {
    int i = 0;
    std::string what;
    if (!fd.qdd.allFinite()) {
      while (std::isfinite(fd.qdd[i])) ++i;
      what = "acceleration of '" + label(km.q_names(), i) + "' is " + number_text(fd.qdd[i]);
    } else {
      while (std::isfinite(fd.loop_forces[i])) ++i;
      what = "loop force " + std::to_string(i) + " is " + number_text(fd.loop_forces[i]);
    }
    if (!tau.allFinite()) what += " (tau is not finite)";
    dynamics_error(km, q, &qd, p, "forward dynamics", "forward dynamics: " + what, NAN);
  }
  return fd;
}

AssemblyResult checked_assemble(const DynamicModel& model, const Eigen::VectorXd& q0,
                                const Eigen::VectorXd& p, const std::vector<int>& independent,
                                const ContactSet& on_ground, const AssemblyOptions& options,
                                bool allow_singular) {
  const AssemblyResult r = assemble(model, q0, p, independent, on_ground, options);
  const bool ok = r.converged && std::isfinite(r.residual) && r.q.allFinite() &&
                  (allow_singular || !r.singular);
  if (ok) return r;
  std::string held;
  for (int i : independent) held += (held.empty() ? "" : ", ") + label(model.kernels().q_names(), i);
  dynamics_error(model.kernels(), r.q.size() == q0.size() ? r.q : q0, nullptr, p, "loop closure",
                 std::string(r.converged ? "singular loop closure" : "loop closure failed") +
                     " (" + std::to_string(r.equations) + " equations, " +
                     std::to_string(r.unknowns) + " dependent coordinates, holding " +
                     (held.empty() ? "none" : held) + "): " + r.message +
                     "; residual " + number_text(r.residual) + " after " +
                     std::to_string(r.iterations) + " iterations",
                 r.residual);
}

}  // namespace sinew
