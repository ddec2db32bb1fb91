#include "examples/linear_motor/certificate.h"

#include <nlopt.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <functional>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <random>

#include "runtime/parallel_for.h"

namespace sinew::linear_motor {
namespace {

constexpr double kPi = M_PI;
// specs/human_leg_motors.yaml (checked against the generated lever arms in
// tests/unit/test_linear_motor_certificate.cpp)
constexpr double kCalf = 0.426, kThigh = 0.424;

// One attachment point: joint centre `origin` (0 ankle, 1 knee, 2 hip) plus d (cos, sin) of
// the angle theta_body + offset + sign * x[angle] (sign 0: no angle variable).
struct End {
  int origin, body;
  double offset;
  int sign, d, angle;
};
struct MotorGeometry {
  End a, b;
};
// the motors of specs/human_leg_motors.yaml; bodies 0 ground, 1 calf, 2 thigh, 3 trunk
const MotorGeometry kGeometry[kMotorTypes] = {
    {{0, 0, kPi / 2, -1, 0, 1}, {0, 1, kPi / 2, 0, 2, -1}},   // Ma
    {{0, 0, -kPi / 2, 1, 0, 1}, {1, 2, kPi / 2, 1, 2, 3}},    // Mak
    {{1, 1, kPi / 2, -1, 0, 1}, {1, 2, kPi / 2, 0, 2, -1}},   // Mk
    {{1, 1, -kPi / 2, 1, 0, 1}, {2, 3, kPi / 2, 1, 2, 3}},    // Mkh
    {{2, 2, kPi / 2, -1, 0, 1}, {2, 3, kPi / 2, 0, 2, -1}}};  // Mh

struct Pose {
  Eigen::Vector2d joint[3];
  double theta[4];
};
Pose pose(const Eigen::Vector3d& q) {
  Pose p;
  p.theta[0] = 0;
  p.theta[1] = q[0];
  p.theta[2] = q[0] + q[1];
  p.theta[3] = q[0] + q[1] + q[2];
  p.joint[0] = Eigen::Vector2d(0, 0);  // only differences matter
  p.joint[1] = p.joint[0] + kCalf * Eigen::Vector2d(-std::sin(p.theta[1]), std::cos(p.theta[1]));
  p.joint[2] = p.joint[1] + kThigh * Eigen::Vector2d(-std::sin(p.theta[2]), std::cos(p.theta[2]));
  return p;
}

struct Iv {
  double lo, hi;
};
Iv operator+(Iv a, Iv b) { return {a.lo + b.lo, a.hi + b.hi}; }
Iv operator-(Iv a) { return {-a.hi, -a.lo}; }
Iv operator*(Iv a, Iv b) {
  const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}
Iv operator+(double c, Iv a) { return {c + a.lo, c + a.hi}; }
double max_abs(Iv a) { return std::max(std::abs(a.lo), std::abs(a.hi)); }
double min_sq(Iv a) { return a.lo > 0 ? a.lo * a.lo : a.hi < 0 ? a.hi * a.hi : 0; }
double max_sq(Iv a) { return std::max(a.lo * a.lo, a.hi * a.hi); }
// the exact range of cos over [a, b]
Iv cos_iv(Iv x) {
  if (x.hi - x.lo >= 2 * kPi) return {-1, 1};
  const double ca = std::cos(x.lo), cb = std::cos(x.hi);
  Iv r{std::min(ca, cb), std::max(ca, cb)};
  if (2 * kPi * std::ceil(x.lo / (2 * kPi)) <= x.hi) r.hi = 1;
  if (kPi + 2 * kPi * std::ceil((x.lo - kPi) / (2 * kPi)) <= x.hi) r.lo = -1;
  return r;
}
Iv sin_iv(Iv x) { return cos_iv({x.lo - kPi / 2, x.hi - kPi / 2}); }

// the end point relative to joint j, as intervals over the box
void end_iv(const End& e, const Pose& p, int j, const double* lo, const double* hi, Iv* x,
            Iv* y, double* reach) {
  const Eigen::Vector2d c = p.joint[e.origin] - p.joint[j];
  const double base = p.theta[e.body] + e.offset;
  Iv phi{base, base};
  if (e.sign > 0) phi = {base + lo[e.angle], base + hi[e.angle]};
  if (e.sign < 0) phi = {base - hi[e.angle], base - lo[e.angle]};
  const Iv d{lo[e.d], hi[e.d]};
  *x = c.x() + d * cos_iv(phi);
  *y = c.y() + d * sin_iv(phi);
  *reach = c.norm() + hi[e.d];
}

Eigen::Vector2d end_point(const End& e, const Pose& p, int j, const double* x) {
  const double phi = p.theta[e.body] + e.offset + (e.sign ? e.sign * x[e.angle] : 0.0);
  return p.joint[e.origin] - p.joint[j] + x[e.d] * Eigen::Vector2d(std::cos(phi), std::sin(phi));
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

double lever_arm(int motor, int joint, const Eigen::Vector3d& q, const double* x) {
  const MotorGeometry& g = kGeometry[motor];
  const Pose p = pose(q);
  const Eigen::Vector2d a = end_point(g.a, p, joint, x), b = end_point(g.b, p, joint, x);
  const double len = (b - a).norm();
  return len > 0 ? std::abs(cross(b, -a)) / len : 0.0;
}

double moment(int motor, int joint, const Eigen::Vector3d& q, const double* x) {
  const MotorGeometry& g = kGeometry[motor];
  const Pose p = pose(q);
  return cross(end_point(g.b, p, joint, x), -end_point(g.a, p, joint, x));
}

namespace {

// Both attachment points of a motor relative to joint `joint` over the box [lo, hi], with
// the radii they can reach
struct EndsIv {
  Iv ax, ay, bx, by;
  double ra = 0, rb = 0;
};

EndsIv ends_iv(int motor, int joint, const Eigen::Vector3d& q, const double* lo,
               const double* hi) {
  const MotorGeometry& g = kGeometry[motor];
  const Pose p = pose(q);
  EndsIv e;
  end_iv(g.a, p, joint, lo, hi, &e.ax, &e.ay, &e.ra);
  end_iv(g.b, p, joint, lo, hi, &e.bx, &e.by, &e.rb);
  return e;
}

}  // namespace

double lever_arm_bound(int motor, int joint, const Eigen::Vector3d& q, const double* lo,
                       const double* hi) {
  const EndsIv e = ends_iv(motor, joint, q, lo, hi);
  const Iv &ax = e.ax, &ay = e.ay, &bx = e.bx, &by = e.by;
  const double ra = e.ra, rb = e.rb;
  // u = B - O_j, v = O_j - A: lever = |cross(u, v)| / |u + v|
  const Iv vx = -ax, vy = -ay;
  const Iv n = bx * vy + -(by * vx);
  const double len2 = min_sq(bx + vx) + min_sq(by + vy);
  const double reach_a = std::min(ra, std::sqrt(max_sq(ax) + max_sq(ay)));
  const double reach_b = std::min(rb, std::sqrt(max_sq(bx) + max_sq(by)));
  double ub = std::min(reach_a, reach_b);
  if (len2 > 0) ub = std::min(ub, max_abs(n) / std::sqrt(len2));
  return ub + 1e-12;
}

namespace {

Iv moment_iv(int motor, int joint, const Eigen::Vector3d& q, const double* lo, const double* hi) {
  const EndsIv e = ends_iv(motor, joint, q, lo, hi);
  return e.bx * -e.ay + -(e.by * -e.ax);
}
double min_abs(Iv a) { return a.lo > 0 ? a.lo : a.hi < 0 ? -a.hi : 0; }

// what a design x of the motor needs at sample i (point), and a lower bound of that over a box
using PointNeed = std::function<double(size_t, const double*)>;
using BoxNeed = std::function<double(size_t, const double*, const double*)>;

// the branch and bound over the motor's attachment box on the samples S only: a lower bound of
// min over x of max over S of point(i, x), and the best x found with its value over S
MotorBound bound_on(const LegDesigner& d, int motor, const std::vector<size_t>& S,
                    const PointNeed& point, const BoxNeed& box_need, double tol, long max_boxes) {
  MotorBound out;
  out.motor = motor;
  const int n = is_mono(motor) ? 3 : 4;
  struct Box {
    double bound;
    std::array<double, 4> lo, hi;
    bool operator<(const Box& o) const { return bound > o.bound; }  // smallest on top
  };
  std::priority_queue<Box> open;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_x(static_cast<size_t>(n));
  // max over S; stops once above limit
  auto value = [&](const double* x, double limit) {
    double f = 0;
    for (size_t t = 0; t < S.size() && f <= limit; ++t) f = std::max(f, point(S[t], x));
    return f;
  };
  auto bound = [&](const Box& b, double limit) {
    double f = 0;
    for (size_t t = 0; t < S.size() && f <= limit; ++t)
      f = std::max(f, box_need(S[t], b.lo.data(), b.hi.data()));
    return f;
  };
  // a box: bound it; keep it unless it cannot beat the incumbent; try its centre
  auto consider = [&](Box b) {
    ++out.boxes;
    std::array<double, 4> c{};
    for (int v = 0; v < n; ++v) c[static_cast<size_t>(v)] = 0.5 * (b.lo[v] + b.hi[v]);
    const double fc = value(c.data(), best);
    if (fc < best) {
      best = fc;
      best_x.assign(c.begin(), c.begin() + n);
    }
    b.bound = bound(b, best);
    if (b.bound < best) open.push(b);
  };
  for (int branch : is_mono(motor) ? std::vector<int>{1, -1} : std::vector<int>{0}) {
    std::vector<double> lo, hi;
    d.region(motor, branch, lo, hi);
    if (!is_mono(motor)) lo[1] = lo[3] = -kPi, hi[1] = hi[3] = kPi;
    Box b{};
    bool empty = false;
    for (int v = 0; v < n; ++v) {
      b.lo[static_cast<size_t>(v)] = lo[static_cast<size_t>(v)];
      b.hi[static_cast<size_t>(v)] = hi[static_cast<size_t>(v)];
      empty = empty || lo[static_cast<size_t>(v)] > hi[static_cast<size_t>(v)];
    }
    if (!empty) consider(b);
  }
  const MotorGeometry& g = kGeometry[motor];
  while (!open.empty() && out.boxes < max_boxes) {
    const Box b = open.top();
    if (b.bound >= best * (1 - tol)) break;
    open.pop();
    if (b.bound >= best) continue;  // the incumbent improved since it was queued
    // split the widest side, an angle measured as the arc it sweeps at its end's largest d
    int split = 0;
    double widest = -1;
    for (int v = 0; v < n; ++v) {
      double w = b.hi[v] - b.lo[v];
      if (v == g.a.angle) w *= b.hi[g.a.d];
      if (v == g.b.angle) w *= b.hi[g.b.d];
      if (w > widest) widest = w, split = v;
    }
    const double mid = 0.5 * (b.lo[split] + b.hi[split]);
    Box left = b, right = b;
    left.hi[split] = mid;
    right.lo[split] = mid;
    consider(left);
    consider(right);
  }
  out.upper = best;
  out.lower = open.empty() ? best : std::min(best, open.top().bound);
  out.x = best_x;
  return out;
}

// Cutting planes on the samples: a bound over any subset S of D is a bound over D. S starts
// as the 16 first of `order`; after each branch and bound its design is evaluated on all of
// D and the (up to 8) samples where it needs more than over S join S, until none does or the
// bound is within tol of the design's value on all of D.
MotorBound cutting_planes(const LegDesigner& d, int motor, const std::vector<size_t>& order,
                          const PointNeed& point, const BoxNeed& box_need, double tol,
                          long max_boxes) {
  const auto t0 = std::chrono::steady_clock::now();
  const size_t N = d.samples().size();
  std::vector<char> in(N, 0);
  std::vector<size_t> S;
  for (size_t k = 0; k < std::min<size_t>(16, order.size()); ++k) in[order[k]] = 1, S.push_back(order[k]);
  MotorBound out;
  long boxes = 0;
  for (int round = 0;; ++round) {
    out = bound_on(d, motor, S, point, box_need, tol, max_boxes - boxes);
    boxes += out.boxes;
    std::vector<std::pair<double, size_t>> need;
    double f_all = 0;
    for (size_t i = 0; i < N; ++i) {
      const double f = point(i, out.x.data());
      f_all = std::max(f_all, f);
      if (f > out.upper * (1 + 1e-12) && !in[i]) need.push_back({f, i});
    }
    out.upper = f_all;
    if (need.empty() || out.lower >= f_all * (1 - tol) || boxes >= max_boxes || round > 50) break;
    std::sort(need.rbegin(), need.rend());
    for (size_t k = 0; k < std::min<size_t>(8, need.size()); ++k)
      in[need[k].second] = 1, S.push_back(need[k].second);
  }
  out.boxes = boxes;
  out.lower = std::min(out.lower, out.upper);
  out.closed = out.lower >= out.upper * (1 - tol);
  out.seconds = seconds_since(t0);
  return out;
}

std::vector<size_t> by_torque(const LegDesigner& d, int joint) {
  const auto& s = d.samples();
  std::vector<size_t> order(s.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t i, size_t k) {
    return std::abs(s[i].tau[joint]) > std::abs(s[k].tau[joint]);
  });
  return order;
}

}  // namespace

MotorBound single_motor_bound(const LegDesigner& d, int motor, int joint, double tol,
                              long max_boxes) {
  const auto& s = d.samples();
  const PointNeed point = [&](size_t i, const double* x) {
    const double h = lever_arm(motor, joint, s[i].q, x);
    return h > 0 ? std::abs(s[i].tau[joint]) / h : std::numeric_limits<double>::infinity();
  };
  const BoxNeed box = [&](size_t i, const double* lo, const double* hi) {
    return std::abs(s[i].tau[joint]) / lever_arm_bound(motor, joint, s[i].q, lo, hi);
  };
  MotorBound out = cutting_planes(d, motor, by_torque(d, joint), point, box, tol, max_boxes);
  out.joint = joint;
  return out;
}

MotorBound pair_bound(const LegDesigner& d, int motor, int alone, int shared, int other,
                      double tol, long max_boxes) {
  const auto& s = d.samples();
  // the other motor's largest lever arm at the shared joint over its whole box, per sample
  std::vector<double> other_arm(s.size(), 0.0);
  for (int branch : is_mono(other) ? std::vector<int>{1, -1} : std::vector<int>{0}) {
    std::vector<double> lo, hi;
    d.region(other, branch, lo, hi);
    if (!is_mono(other)) lo[1] = lo[3] = -kPi, hi[1] = hi[3] = kPi;
    bool empty = false;
    for (size_t v = 0; v < lo.size(); ++v) empty = empty || lo[v] > hi[v];
    if (empty) continue;
    for (size_t i = 0; i < s.size(); ++i)
      other_arm[i] = std::max(other_arm[i], lever_arm_bound(other, shared, s[i].q, lo.data(), hi.data()));
  }
  const PointNeed point = [&](size_t i, const double* x) {
    const double h = lever_arm(motor, alone, s[i].q, x);
    const double na = moment(motor, alone, s[i].q, x), ns = moment(motor, shared, s[i].q, x);
    if (!(h > 0) || na == 0) return std::numeric_limits<double>::infinity();
    const double rest = std::abs(s[i].tau[shared] - s[i].tau[alone] * ns / na);
    return std::max(std::abs(s[i].tau[alone]) / h, rest / other_arm[i]);
  };
  const BoxNeed box = [&](size_t i, const double* lo, const double* hi) {
    const double own = std::abs(s[i].tau[alone]) / lever_arm_bound(motor, alone, s[i].q, lo, hi);
    const Iv na = moment_iv(motor, alone, s[i].q, lo, hi);
    if (na.lo <= 0 && na.hi >= 0) return own;  // the ratio is unbounded over the box
    const Iv ns = moment_iv(motor, shared, s[i].q, lo, hi);
    const Iv ratio = ns * Iv{1 / na.hi, 1 / na.lo};
    const Iv rest = s[i].tau[shared] + Iv{-s[i].tau[alone], -s[i].tau[alone]} * ratio;
    // widened by 1e-9 relative for rounding
    return std::max(own, min_abs(rest) * (1 - 1e-9) / other_arm[i]);
  };
  MotorBound out = cutting_planes(d, motor, by_torque(d, alone), point, box, tol, max_boxes);
  out.joint = alone;
  return out;
}

namespace {

// The global stage's box over all branches of an architecture: a mono-articular motor's
// angle u in [0, w+ + w-) maps to the + branch interval, then the - branch interval.
struct GlobalBox {
  std::vector<int> params;            // kernel parameter index per variable
  std::vector<double> lo, hi;         // of the search variables
  std::vector<int> split;             // per variable: -1, or the + branch width follows
  std::vector<double> lo_plus, lo_minus, width_plus;
};

GlobalBox global_box(const LegDesigner& d, const Architecture& arch) {
  GlobalBox g;
  for (int m : arch.motors) {
    const std::vector<std::string> names = d.motor_params(m);
    std::vector<double> lp, hp, lm, hm;
    d.region(m, 1, lp, hp);
    if (is_mono(m)) d.region(m, -1, lm, hm);
    for (size_t v = 0; v < names.size(); ++v) {
      g.params.push_back(d.param(names[v]));
      double lo = lp[v], hi = hp[v];
      int split = -1;
      double lplus = 0, lminus = 0, wplus = 0;
      if (!is_mono(m) && names[v][0] == 'q') lo = -kPi, hi = kPi;
      if (is_mono(m) && v == 1) {
        // both branches, laid end to end (an empty branch has width 0)
        wplus = std::max(0.0, hp[v] - lp[v]);
        const double wminus = std::max(0.0, hm[v] - lm[v]);
        lplus = lp[v];
        lminus = lm[v];
        lo = 0;
        hi = wplus + wminus;
        split = 1;
      }
      g.lo.push_back(lo);
      g.hi.push_back(hi);
      g.split.push_back(split);
      g.lo_plus.push_back(lplus);
      g.lo_minus.push_back(lminus);
      g.width_plus.push_back(wplus);
    }
  }
  return g;
}

Eigen::VectorXd kernel_params(const LegDesigner& d, const GlobalBox& g, const double* u) {
  Eigen::VectorXd p = d.defaults();
  for (size_t v = 0; v < g.params.size(); ++v) {
    double x = u[v];
    if (g.split[v] >= 0)
      x = x < g.width_plus[v] ? g.lo_plus[v] + x : g.lo_minus[v] + (x - g.width_plus[v]);
    p[g.params[v]] = x;
  }
  return p;
}

// the n best points of a stream, by value
struct Keep {
  size_t n;
  std::vector<std::pair<double, Eigen::VectorXd>> best;
  double limit() const {
    return best.size() < n ? std::numeric_limits<double>::infinity() : best.back().first;
  }
  void offer(double v, const Eigen::VectorXd& p) {
    if (!(v < limit())) return;
    auto at = std::upper_bound(best.begin(), best.end(), v,
                               [](double a, const auto& b) { return a < b.first; });
    best.insert(at, {v, p});
    if (best.size() > n) best.pop_back();
  }
};

void polish(GlobalRun& run, const Keep& keep, const LegDesigner& judge, const LegDesigner& pol,
            const Architecture& arch) {
  std::vector<Eigen::VectorXd> starts;
  for (const auto& k : keep.best) starts.push_back(k.second);
  run.polish_starts = static_cast<int>(starts.size());
  run.global_cost = keep.best.empty() ? std::numeric_limits<double>::infinity()
                                      : keep.best.front().first;
  const DesignResult r = pol.refine(arch, starts);
  run.local_evaluations += r.evaluations;
  if (r.motors.empty()) {
    run.result = r;
    return;
  }
  DesignResult e = judge.evaluate(arch, pol.params(r));
  e.converged = r.converged;
  e.message = r.message;
  e.starts = r.starts;
  e.evaluations = r.evaluations;
  run.result = e;
}

}  // namespace

GlobalRun direct_search(const LegDesigner& judge, const LegDesigner& pol, const Architecture& arch,
                        long budget, int polish_starts) {
  const auto t0 = std::chrono::steady_clock::now();
  GlobalRun run;
  run.method = "DIRECT-L";
  run.budget = budget;
  const GlobalBox g = global_box(judge, arch);
  // DIRECT needs a value everywhere: points that need more than 5 times the paper's bound are
  // cut short there (their value is mu times the largest force seen up to that sample)
  const double cap = 5 * judge.options().mu * judge.lower_bound(arch);
  Keep keep{static_cast<size_t>(polish_starts), {}};
  struct Data {
    const LegDesigner* d;
    const GlobalBox* g;
    const Architecture* arch;
    Keep* keep;
    double cap;
    long evaluations;
  } data{&judge, &g, &arch, &keep, cap, 0};
  nlopt::opt opt(nlopt::GN_DIRECT_L, static_cast<unsigned>(g.lo.size()));
  opt.set_lower_bounds(g.lo);
  opt.set_upper_bounds(g.hi);
  opt.set_maxeval(static_cast<int>(budget));
  opt.set_min_objective(
      [](unsigned, const double* u, double*, void* raw) {
        Data& dd = *static_cast<Data*>(raw);
        ++dd.evaluations;
        const Eigen::VectorXd p = kernel_params(*dd.d, *dd.g, u);
        const double f = dd.d->cost(*dd.arch, p, dd.cap);
        if (f <= dd.cap) dd.keep->offer(f, p);
        // the logarithm (same minimiser): near-singular designs do not dominate DIRECT's
        // estimate of the slope
        return std::isfinite(f) ? std::log(f) : 100.0;
      },
      &data);
  std::vector<double> u(g.lo.size());
  for (size_t v = 0; v < u.size(); ++v) u[v] = 0.5 * (g.lo[v] + g.hi[v]);
  double f = 0;
  try {
    opt.optimize(u, f);
  } catch (const std::exception&) {
    // NLopt reports a reached maxeval as a result, not an exception; anything else leaves
    // the points evaluated so far, which the polish uses
  }
  run.evaluations = data.evaluations;
  polish(run, keep, judge, pol, arch);
  run.seconds = seconds_since(t0);
  return run;
}

GlobalRun halton_search(const LegDesigner& judge, const LegDesigner& pol, const Architecture& arch,
                        long points, int short_starts, int short_evaluations,
                        int polish_starts) {
  const auto t0 = std::chrono::steady_clock::now();
  GlobalRun run;
  run.method = "Halton";
  run.budget = points;
  const GlobalBox g = global_box(judge, arch);
  const size_t n = g.lo.size();
  // scrambled Halton: base = the v-th prime, each digit through a fixed random permutation
  // that keeps 0 (seed 2026), so the high dimensions do not correlate as plain Halton's do
  static const int kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};
  std::mt19937 rng(2026);
  std::vector<std::vector<int>> perm(n);
  for (size_t v = 0; v < n; ++v) {
    perm[v].resize(static_cast<size_t>(kPrimes[v]));
    std::iota(perm[v].begin(), perm[v].end(), 0);
    std::shuffle(perm[v].begin() + 1, perm[v].end(), rng);
  }
  Keep keep{static_cast<size_t>(short_starts), {}};
  std::vector<double> u(n);
  for (long k = 1; k <= points; ++k) {
    for (size_t v = 0; v < n; ++v) {
      const int b = kPrimes[v];
      double r = 0, f = 1.0 / b;
      for (long i = k; i > 0; i /= b, f /= b) r += f * perm[v][static_cast<size_t>(i % b)];
      u[v] = g.lo[v] + (g.hi[v] - g.lo[v]) * r;
    }
    const Eigen::VectorXd p = kernel_params(judge, g, u.data());
    const double limit = keep.limit();
    const double f = judge.cost(arch, p, limit);
    if (f <= limit) keep.offer(f, p);
  }
  run.evaluations = points;
  // multistart: an SLSQP run of at most short_evaluations from each kept point, on parallel
  // threads; the polish_starts best of those are polished in full
  DesignOptions o = pol.options();
  o.max_evaluations = short_evaluations;
  const LegDesigner quick(pol.kernels(), pol.samples(), o);
  std::vector<std::pair<double, Eigen::VectorXd>> ends(keep.best.size());
  std::vector<long> local(keep.best.size(), 0);
  parallel_for(keep.best.size(), 0, [&](size_t i) {
    const DesignResult r = quick.refine(arch, {keep.best[i].second});
    local[i] = r.evaluations;
    ends[i] = {r.motors.empty() ? std::numeric_limits<double>::infinity()
                                : o.mu * r.c1 + r.c2,
               r.motors.empty() ? keep.best[i].second : quick.params(r)};
  });
  for (long e : local) run.local_evaluations += e;
  Keep second{static_cast<size_t>(polish_starts), {}};
  for (const auto& e : ends) second.offer(e.first, e.second);
  polish(run, second, judge, pol, arch);
  run.global_cost = keep.best.empty() ? run.global_cost : keep.best.front().first;
  run.seconds = seconds_since(t0);
  return run;
}

namespace {

const char* const kJoint[3] = {"ankle", "knee", "hip"};

nlohmann::json search_json(const GlobalRun& g, double mu) {
  const bool ok = !g.result.motors.empty();
  return {{"method", g.method},
          {"budget", g.budget},
          {"evaluations", g.evaluations},
          {"global_stage_cost", std::isfinite(g.global_cost) ? nlohmann::json(g.global_cost)
                                                             : nlohmann::json(nullptr)},
          {"polish_starts", g.polish_starts},
          {"local_evaluations", g.local_evaluations},
          {"C1", ok ? nlohmann::json(g.result.c1) : nlohmann::json(nullptr)},
          {"C2", ok ? nlohmann::json(g.result.c2) : nlohmann::json(nullptr)},
          {"cost", ok ? nlohmann::json(mu * g.result.c1 + g.result.c2) : nlohmann::json(nullptr)},
          {"seconds", g.seconds}};
}

}  // namespace

nlohmann::json certify(const LegDesigner& fast, const LegDesigner& full,
                       const std::vector<DesignResult>& results, const CertificateOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const double mu = full.options().mu;
  // the lone motors: a joint that one motor of an architecture spans alone
  struct Pair {
    int motor, joint;
  };
  std::vector<Pair> pairs;
  for (const Architecture& a : architectures())
    for (int j = 0; j < 3; ++j) {
      int count = 0, lone = -1;
      for (int m : a.motors)
        for (int s : spanned_joints(m))
          if (s == j) ++count, lone = m;
      if (count != 1) continue;
      bool seen = false;
      for (const Pair& p : pairs) seen = seen || (p.motor == lone && p.joint == j);
      if (!seen) pairs.push_back({lone, j});
    }
  std::vector<MotorBound> bounds(pairs.size());
  parallel_for(pairs.size(), 0, [&](size_t i) {
    bounds[i] = single_motor_bound(full, pairs[i].motor, pairs[i].joint, o.bound_tol,
                                   o.bound_boxes);
  });
  nlohmann::json lone = nlohmann::json::array();
  for (const MotorBound& b : bounds) {
    nlohmann::json x = nlohmann::json::object();
    const std::vector<std::string> names = full.motor_params(b.motor);
    for (size_t v = 0; v < names.size() && v < b.x.size(); ++v) x[names[v]] = b.x[v];
    lone.push_back({{"motor", motor_name(b.motor)},
                    {"joint", kJoint[b.joint]},
                    {"lower", b.lower},
                    {"upper", b.upper},
                    {"closed", b.closed},
                    {"boxes", b.boxes},
                    {"seconds", b.seconds},
                    {"attachment", x}});
  }
  // per architecture: its bounds and searches, on parallel threads (each in its own slot)
  std::vector<nlohmann::json> slots(results.size());
  parallel_for(results.size(), 0, [&](size_t slot) {
    const DesignResult& r = results[slot];
    const Architecture& a = r.arch;
    nlohmann::json c = {{"number", a.number}};
    const double paper = full.lower_bound(a);
    double best_bound = paper;
    nlohmann::json used = nlohmann::json::array();
    for (size_t i = 0; i < pairs.size(); ++i) {
      int count = 0;
      bool has = false;
      for (int m : a.motors)
        for (int s : spanned_joints(m))
          if (s == pairs[i].joint) ++count, has = has || m == pairs[i].motor;
      if (count != 1 || !has) continue;
      used.push_back({{"motor", motor_name(pairs[i].motor)},
                      {"joint", kJoint[pairs[i].joint]},
                      {"lower", bounds[i].lower}});
      best_bound = std::max(best_bound, bounds[i].lower);
    }
    // where the lone motors leave C1 more than search_gap above: the pair bounds, for a
    // bi-articular motor alone on one joint that shares the other with one motor
    nlohmann::json pair_json = nlohmann::json::array();
    if (!r.motors.empty() && r.c1 > best_bound * (1 + o.search_gap))
      for (int m : a.motors) {
        if (is_mono(m)) continue;
        const std::vector<int> js = spanned_joints(m);
        for (int k = 0; k < 2; ++k) {
          const int alone = js[static_cast<size_t>(k)], shared = js[static_cast<size_t>(1 - k)];
          std::vector<int> on_alone, on_shared;
          for (int x : a.motors)
            for (int jj : spanned_joints(x)) {
              if (jj == alone) on_alone.push_back(x);
              if (jj == shared && x != m) on_shared.push_back(x);
            }
          if (on_alone.size() != 1 || on_shared.size() != 1) continue;
          const MotorBound b =
              pair_bound(full, m, alone, shared, on_shared[0], o.bound_tol, o.bound_boxes);
          pair_json.push_back({{"motor", motor_name(m)},
                               {"alone_on", kJoint[alone]},
                               {"shares", kJoint[shared]},
                               {"with", motor_name(on_shared[0])},
                               {"lower", b.lower},
                               {"upper", b.upper},
                               {"closed", b.closed},
                               {"boxes", b.boxes},
                               {"seconds", b.seconds}});
          best_bound = std::max(best_bound, b.lower);
        }
      }
    c["bounds"] = {{"paper", paper}, {"lone_motors", used}, {"pairs", pair_json}, {"best", best_bound}};
    if (r.motors.empty()) {
      c["C1"] = nullptr;
      slots[slot] = c;
      return;
    }
    c["optimiser"] = {{"C1", r.c1}, {"C2", r.c2}, {"cost", mu * r.c1 + r.c2},
                      {"starts", r.starts}, {"evaluations", r.evaluations}};
    std::string from = "optimiser";
    DesignResult best = r;  // the smallest mu C1 + C2 of the optimiser and the searches
    nlohmann::json searches = nlohmann::json::array();
    if (r.c1 > best_bound * (1 + o.search_gap)) {
      // DIRECT-L; where it and the optimiser differ by more than 0.1 % in mu C1 + C2, the
      // Halton multistart as well. The best two of the (two or three) methods must agree.
      std::vector<std::pair<double, std::string>> costs{{mu * r.c1 + r.c2, "optimiser"}};
      std::vector<GlobalRun> runs;
      runs.push_back(direct_search(full, fast, a, o.direct_budget, o.polish_starts));
      auto cost_of = [&](const GlobalRun& g) {
        return g.result.motors.empty() ? std::numeric_limits<double>::infinity()
                                       : mu * g.result.c1 + g.result.c2;
      };
      if (std::abs(cost_of(runs[0]) / costs[0].first - 1) > 1e-3)
        runs.push_back(halton_search(full, fast, a, o.halton_points, o.halton_starts, 400, 1));
      for (const GlobalRun& g : runs) {
        searches.push_back(search_json(g, mu));
        const double cost = cost_of(g);
        costs.push_back({cost, g.method});
        if (cost < mu * best.c1 + best.c2 - 1e-9 * cost) best = g.result, from = g.method;
      }
      std::sort(costs.begin(), costs.end());
      const bool two = std::isfinite(costs[1].first);
      c["agreement_percent"] =
          two ? nlohmann::json(100 * (costs[1].first / costs[0].first - 1)) : nlohmann::json(nullptr);
      c["agreeing"] = {costs[0].second, costs[1].second};
    }
    c["searches"] = searches;
    nlohmann::json params = nlohmann::json::object(), per_motor = nlohmann::json::array();
    for (const MotorDesign& m : best.motors) {
      for (size_t i = 0; i < m.names.size(); ++i) params[m.names[i]] = m.values[i];
      per_motor.push_back(m.c1);
    }
    c["design_from"] = from;
    c["params"] = params;
    c["C1_per_motor"] = per_motor;
    c["C1"] = best.c1;
    c["C2"] = best.c2;
    c["cost"] = mu * best.c1 + best.c2;
    c["gap_percent"] = 100 * (best.c1 / best_bound - 1);
    c["paper_gap_percent"] = 100 * (best.c1 / paper - 1);
    // what it certifies, in words
    char text[320];
    const double gap = 100 * (best.c1 / best_bound - 1);
    if (gap <= 0.01)
      std::snprintf(text, sizeof text, "C1 at a certified lower bound: optimal in C1");
    else if (!c.contains("agreement_percent") || c["agreement_percent"].is_null())
      std::snprintf(text, sizeof text, "C1 %.1f %% above a certified lower bound", gap);
    else
      std::snprintf(text, sizeof text,
                    "C1 %.1f %% above a certified lower bound; the best design is evidence: %s "
                    "and %s agree within %.3f %% of mu C1 + C2, not a proof",
                    gap, c["agreeing"][0].get<std::string>().c_str(),
                    c["agreeing"][1].get<std::string>().c_str(),
                    c["agreement_percent"].get<double>());
    c["certifies"] = text;
    slots[slot] = c;
  });
  nlohmann::json archs = nlohmann::json::array();
  for (const nlohmann::json& c : slots) archs.push_back(c);
  return {{"architectures", archs},
          {"lone_motor_bounds", lone},
          {"options",
           {{"bound_tol", o.bound_tol},
            {"bound_boxes", o.bound_boxes},
            {"search_gap", o.search_gap},
            {"direct_budget", o.direct_budget},
            {"halton_points", o.halton_points},
            {"halton_starts", o.halton_starts},
            {"polish_starts", o.polish_starts}}},
          {"seconds", seconds_since(t0)}};
}

nlohmann::json counter_examples(const KernelModel& kernels, const std::vector<Motion>& motions) {
  struct Variant {
    std::string name, description;
    std::vector<Motion> motions;
  };
  std::vector<Variant> variants;
  {
    Variant v{"without_stance", "D without the walking stance phase", {}};
    for (const Motion& m : motions)
      if (m.name != "walk_stance") v.motions.push_back(m);
    variants.push_back(v);
  }
  // D with only the stance samples that keep(sample) holds
  auto stance_without = [&](std::string name, std::string description, auto keep) {
    Variant v{std::move(name), std::move(description), motions};
    for (Motion& m : v.motions)
      if (m.name == "walk_stance") {
        std::vector<MotionSample> kept;
        for (const MotionSample& s : m.samples)
          if (keep(s)) kept.push_back(s);
        m.samples = kept;
      }
    variants.push_back(v);
  };
  // the push-off: the end of the stance, the only part of D where the ankle torque exceeds
  // half its peak
  double peak = 0;
  for (const Motion& m : motions)
    for (const MotionSample& s : m.samples) peak = std::max(peak, std::abs(s.tau[0]));
  stance_without("without_push_off",
                 "D without the stance samples where the ankle torque exceeds half its peak (the "
                 "push-off)",
                 [&](const MotionSample& s) { return std::abs(s.tau[0]) <= 0.5 * peak; });
  stance_without("without_loading_response",
                 "D without the stance samples where the ankle torque is negative (the loading "
                 "response after heel strike)",
                 [](const MotionSample& s) { return s.tau[0] >= 0; });
  const Architecture a5 = architectures()[4];
  std::vector<nlohmann::json> out(variants.size());
  parallel_for(variants.size(), 0, [&](size_t i) {
    const std::vector<DesignSample> d = design_samples(variants[i].motions);
    const LegDesigner judge(kernels, d), opt(kernels, thin_samples(d, 250));
    const DesignResult r = opt.optimise(a5);
    const DesignResult e = judge.evaluate(a5, opt.params(r));
    const MotorBound b = single_motor_bound(judge, kMkh, 2, 0.005, 300000);
    Eigen::Vector3d peak = Eigen::Vector3d::Zero();
    for (const DesignSample& s : d) peak = peak.cwiseMax(s.tau.cwiseAbs());
    out[i] = {{"name", variants[i].name},
              {"description", variants[i].description},
              {"samples", d.size()},
              {"C2", e.c2},
              {"max_torque", {{"ankle", peak[0]}, {"knee", peak[1]}, {"hip", peak[2]}}},
              {"C1", e.c1},
              {"paper_bound", e.lower_bound},
              {"above_paper_bound_percent", 100 * (e.c1 / e.lower_bound - 1)},
              {"Mkh_hip_bound", b.lower}};
  });
  return out;
}

}  // namespace sinew::linear_motor
