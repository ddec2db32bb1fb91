#include "runtime/analysis/periodic_orbit.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "runtime/solvers/serial_vector_ops.h"

namespace sinew {
namespace {

struct FlowData {
  const VectorField* field = nullptr;
  bool sensitivity = false;
  Eigen::VectorXd x, f;
  Eigen::MatrixXd J;
};

// y = (x, vec(S)) with S column-major; y' = (f, J S)
int flow_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
  FlowData& d = *static_cast<FlowData*>(data);
  const int n = d.field->n;
  const double* yv = N_VGetArrayPointer(y);
  double* out = N_VGetArrayPointer(ydot);
  d.x = Eigen::Map<const Eigen::VectorXd>(yv, n);
  if (!d.field->eval(t, d.x, d.f, d.sensitivity ? &d.J : nullptr)) return 1;  // recoverable
  if (!d.f.allFinite()) return 1;
  Eigen::Map<Eigen::VectorXd>(out, n) = d.f;
  if (d.sensitivity) {
    Eigen::Map<const Eigen::MatrixXd> S(yv + n, n, n);
    Eigen::Map<Eigen::MatrixXd>(out + n, n, n).noalias() = d.J * S;
  }
  return 0;
}

struct Cvode {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNNonlinearSolver nls = nullptr;
  void* mem = nullptr;
  ~Cvode() {
    if (mem) CVodeFree(&mem);
    if (nls) SUNNonlinSolFree(nls);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

// CVODE's messages go to the Flow's message, not to stderr: a failing trial step of
// Newton is an expected event
void quiet(int, const char*, const char*, char*, void*) {}

std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string s = name ? name : "?";
  free(name);
  return s;
}

}  // namespace

Flow integrate_flow(const VectorField& field, double t0, double t1, const Eigen::VectorXd& x0,
                    bool sensitivity, const FlowOptions& opt,
                    const std::vector<double>& sample_times) {
  Flow out;
  const int n = field.n;
  if (x0.size() != n) throw std::invalid_argument("integrate_flow: x0 has the wrong size");
  const int ny = sensitivity ? n + n * n : n;
  FlowData data;
  data.field = &field;
  data.sensitivity = sensitivity;
  data.J = Eigen::MatrixXd::Zero(n, n);
  Cvode cv;
  if (SUNContext_Create(nullptr, &cv.ctx) != 0) throw std::runtime_error("SUNContext_Create");
  cv.y = N_VNew_Serial(ny, cv.ctx);
  use_compiled_serial_ops(cv.y);  // before CVODE clones it (serial_vector_ops.h says why)
  double* y = N_VGetArrayPointer(cv.y);
  Eigen::Map<Eigen::VectorXd>(y, n) = x0;
  if (sensitivity) Eigen::Map<Eigen::MatrixXd>(y + n, n, n).setIdentity();
  // Adams with fixed-point iteration: the fields here are smooth and not stiff, and a
  // Newton iteration would need the Jacobian of the augmented system (n + n^2 unknowns)
  cv.mem = CVodeCreate(CV_ADAMS, cv.ctx);
  auto check = [&](int flag, const char* what) {
    if (flag < 0) throw std::runtime_error(std::string("integrate_flow: ") + what + ": " +
                                           flag_name(flag));
  };
  check(CVodeInit(cv.mem, flow_rhs, t0, cv.y), "CVodeInit");
  check(CVodeSetErrHandlerFn(cv.mem, quiet, nullptr), "CVodeSetErrHandlerFn");
  check(CVodeSStolerances(cv.mem, opt.rtol, opt.atol), "CVodeSStolerances");
  check(CVodeSetUserData(cv.mem, &data), "CVodeSetUserData");
  cv.nls = SUNNonlinSol_FixedPoint(cv.y, 0, cv.ctx);
  check(CVodeSetNonlinearSolver(cv.mem, cv.nls), "CVodeSetNonlinearSolver");

  // stops: the breaks inside (t0, t1), then t1. CVODE steps to each stop one step at a
  // time; the samples within a step come from its interpolating polynomial (CVodeGetDky),
  // so asking for samples leaves the steps, and x(t1), as they are without them
  std::vector<double> stops;
  for (double b : field.breaks)
    if (b > t0 && b < t1) stops.push_back(b);
  std::sort(stops.begin(), stops.end());
  stops.push_back(t1);
  size_t next_sample = 0;
  N_Vector dense = sample_times.empty() ? nullptr : N_VClone(cv.y);
  struct DenseGuard {
    N_Vector v;
    ~DenseGuard() {
      if (v) N_VDestroy(v);
    }
  } dense_guard{dense};
  auto record = [&](double ts, N_Vector from) {
    out.samples.push_back({ts, Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(from), n)});
    ++next_sample;
  };
  while (next_sample < sample_times.size() && sample_times[next_sample] <= t0)
    record(sample_times[next_sample], cv.y);
  double t = t0;
  for (double stop : stops) {
    check(CVodeSetStopTime(cv.mem, stop), "CVodeSetStopTime");
    long steps = 0;  // of this segment
    while (t < stop) {
      const int flag = CVode(cv.mem, stop, cv.y, &t, CV_ONE_STEP);
      CVodeGetNumSteps(cv.mem, &steps);
      if (flag < 0 || out.steps + steps >= opt.max_steps) {
        out.message = "CVODE failed at t = " + std::to_string(t) + ": " +
                      (flag < 0 ? flag_name(flag)
                                : std::to_string(opt.max_steps) + " steps (max_steps)");
        out.steps += steps;
        return out;
      }
      // the samples up to t (the last step's interpolant covers them: earlier ones were
      // recorded after earlier steps); one at the stop itself is the returned state
      while (next_sample < sample_times.size() && sample_times[next_sample] <= t) {
        const double ts = sample_times[next_sample];
        if (ts == t) {
          record(ts, cv.y);
        } else {
          check(CVodeGetDky(cv.mem, ts, 0, dense), "CVodeGetDky");
          record(ts, dense);
        }
      }
    }
    out.steps += steps;
    if (stop < t1) check(CVodeReInit(cv.mem, t, cv.y), "CVodeReInit");
  }
  while (next_sample < sample_times.size())  // beyond t1 by rounding: at t1
    record(sample_times[next_sample], cv.y);
  out.x = Eigen::Map<const Eigen::VectorXd>(y, n);
  if (sensitivity) out.S = Eigen::Map<const Eigen::MatrixXd>(y + n, n, n);
  out.ok = out.x.allFinite();
  if (!out.ok) out.message = "the flow left the finite numbers";
  return out;
}

Eigen::VectorXcd sorted_eigenvalues(const Eigen::MatrixXd& a) {
  Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(a, false).eigenvalues();
  std::vector<std::complex<double>> v(ev.data(), ev.data() + ev.size());
  std::stable_sort(v.begin(), v.end(), [](const auto& x, const auto& y) {
    return std::abs(x) > std::abs(y);
  });
  for (Eigen::Index i = 0; i < ev.size(); ++i) ev[i] = v[static_cast<size_t>(i)];
  return ev;
}

Orbit find_orbit(const VectorField& field, double t0, double T, const Eigen::MatrixXd& D,
                 const Eigen::VectorXd& guess, const OrbitOptions& opt) {
  Orbit o;
  o.x0 = guess;
  Flow flow = integrate_flow(field, t0, t0 + T, o.x0, true, opt.flow, opt.sample_times);
  if (!flow.ok) {
    o.message = "the first flow failed: " + flow.message;
    return o;
  }
  Eigen::VectorXd r = flow.x - D * o.x0;
  o.residual = r.lpNorm<Eigen::Infinity>();
  while (o.residual > opt.tol && o.iterations < opt.max_iterations) {
    ++o.iterations;
    const Eigen::MatrixXd J = flow.S - D;
    Eigen::VectorXd dx = J.colPivHouseholderQr().solve(-r);
    const double size = dx.lpNorm<Eigen::Infinity>();
    if (!dx.allFinite()) {
      o.message = "singular Newton matrix S - D";
      break;
    }
    if (size > opt.max_step) dx *= opt.max_step / size;
    // halve until the residual decreases
    bool accepted = false;
    for (int k = 0; k <= opt.max_halvings && !accepted; ++k, dx /= 2) {
      const Eigen::VectorXd x = o.x0 + dx;
      Flow trial = integrate_flow(field, t0, t0 + T, x, true, opt.flow, opt.sample_times);
      if (!trial.ok) continue;
      const Eigen::VectorXd rt = trial.x - D * x;
      const double res = rt.lpNorm<Eigen::Infinity>();
      if (res < o.residual || res <= opt.tol) {
        o.x0 = x;
        flow = std::move(trial);
        r = rt;
        o.residual = res;
        accepted = true;
      }
    }
    o.history.push_back(o.residual);
    if (!accepted) {
      o.message = "no Newton step decreases the residual";
      break;
    }
  }
  o.converged = o.residual <= opt.tol;
  if (!o.converged && o.message.empty())
    o.message = "no convergence in " + std::to_string(opt.max_iterations) + " iterations";
  o.xT = flow.x;
  o.S = flow.S;
  o.samples = std::move(flow.samples);
  o.monodromy = D * flow.S;
  o.eigenvalues = sorted_eigenvalues(o.monodromy);
  return o;
}

}  // namespace sinew
