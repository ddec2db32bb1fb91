#include "examples/four_bar_biped/gait_problem.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "examples/four_bar_biped/parametrisation.h"

namespace sinew::biped {

namespace {

constexpr int nP = Layout::size;
constexpr double kObjectiveScale = 1e4;  // N^2 m s

// Rows of g(P) <= 0 (or = 0) with their gradients, and names for the reports.
struct Rows {
  std::vector<double> value;
  std::vector<Vec> grad;
  std::vector<std::string> name;
  bool names = false;
  void add(const std::string& n, double v, const Vec& g) {
    value.push_back(v);
    grad.push_back(g);
    if (names) name.push_back(n);
  }
  void finish(Vec& v, Mat& J, std::vector<std::string>& names_out) const {
    v = Eigen::Map<const Vec>(value.data(), static_cast<Eigen::Index>(value.size()));
    J.resize(static_cast<Eigen::Index>(value.size()), nP);
    for (size_t i = 0; i < grad.size(); ++i) J.row(static_cast<Eigen::Index>(i)) = grad[i].transpose();
    names_out = name;
  }
};

Vec unit(int i) {
  Vec e = Vec::Zero(nP);
  e[i] = 1;
  return e;
}

State empty_state(int n) {
  State s;
  s.q = s.qd = s.qdd = Vec::Zero(n);
  s.Jq = s.Jqd = s.Jqdd = Mat::Zero(n, nP);
  return s;
}

}  // namespace

GaitProblem::GaitProblem(const BipedKernels& b, GaitConfig cfg) : b_(b), cfg_(cfg) {
  const Leg &l1 = b.leg(0), &l2 = b.leg(1);
  ds_.held = {{l1.heel, 0}, {l1.heel, 1}, {l2.toe, 0}, {l2.toe, 1}};
  ds_.independent = {l1.hip, l1.knee, l1.ankle, l2.hip, l2.knee};
  ds_.dependent = {0, 1, 2};
  ss_.held = {{l1.heel, 0}, {l1.heel, 1}, {l1.toe, 1}};
  ss_.independent = b.actuated();
  ss_.dependent = {0, 1, 2};
  for (const Leg* l : {&l1, &l2})
    for (int c : l->passive) {
      ds_.dependent.push_back(c);
      ss_.dependent.push_back(c);
    }
  ds_.dependent.push_back(l2.ankle);
  impact1_held_ = ss_.held;
  impact2_held_ = {{l2.heel, 0}, {l2.heel, 1}, {l1.toe, 0}, {l1.toe, 1}};
  guess_ds_ = Vec::Zero(static_cast<Eigen::Index>(ds_.dependent.size()));
  guess_ss_ = Vec::Zero(static_cast<Eigen::Index>(ss_.dependent.size()));
  guess_ds_[1] = guess_ss_[1] = 0.8;
}

Vec GaitProblem::lower() const {
  Vec lo = Vec::Constant(nP, -3.0);
  lo.segment(Layout::qd_ds, Layout::n_ds).setConstant(-cfg_.speed_max);
  lo.segment(Layout::qd_ss, Layout::n_ss).setConstant(-cfg_.speed_max);
  lo[Layout::d] = 0.1;
  lo[Layout::T_ds] = cfg_.min_double_support;
  return lo;
}

Vec GaitProblem::upper() const {
  Vec hi = Vec::Constant(nP, 3.0);
  hi.segment(Layout::qd_ds, Layout::n_ds).setConstant(cfg_.speed_max);
  hi.segment(Layout::qd_ss, Layout::n_ss).setConstant(cfg_.speed_max);
  hi[Layout::d] = 0.9;
  hi[Layout::T_ds] = 1.0;
  return hi;
}

GaitEvaluation GaitProblem::evaluate(const Vec& P, bool derivatives, bool samples) const {
  (void)derivatives;  // the Jacobians are carried along anyway: they cost little here
  const int n = b_.n();
  const Leg &l1 = b_.leg(0), &l2 = b_.leg(1);
  const double v = cfg_.speed, mu = cfg_.friction, mg = b_.total_mass() * 9.81;
  const double d = P[Layout::d], Tds = P[Layout::T_ds], T = d / v, Tss = T - Tds;
  const Vec dTss = unit(Layout::d) / v - unit(Layout::T_ds);
  GaitEvaluation ev;
  ev.d = d;
  ev.T = T;
  ev.T_ds = Tds;
  Rows eq, in;
  eq.names = in.names = samples;

  auto contact_row = [&](const State& s, int contact, int axis, double& val, Vec& grad) {
    const Mat cp = b_.contact_positions(s.q), cJ = b_.contact_jacobian(s.q);
    val = cp(contact, axis);
    grad = (cJ.row(2 * contact + axis) * s.Jq).transpose();
  };
  auto vertical_velocity = [&](const State& s, const Vec& qd, const Mat& Jqd, int contact,
                               Vec& grad) {
    const Stack st = b_.stack(s.q, Vec(), {{contact, 1}}, true);
    const int k = st.rows();
    grad = (dJv_dq(st.J_dq, k, n, qd).row(k - 1) * s.Jq + st.J.row(k - 1) * Jqd).transpose();
    return st.J.row(k - 1).dot(qd);
  };
  auto set_independent = [&](State& s, const std::vector<int>& idx, int q_at, int qd_at) {
    for (size_t i = 0; i < idx.size(); ++i) {
      const int c = idx[i], j = static_cast<int>(i);
      s.q[c] = P[q_at + j];
      s.Jq(c, q_at + j) = 1;
      s.qd[c] = P[qd_at + j];
      s.Jqd(c, qd_at + j) = 1;
    }
  };
  const Vec zero3 = Vec::Zero(3);
  const Mat zero3J = Mat::Zero(3, nP);
  Vec ds_target = Vec::Zero(4);
  ds_target[2] = b_.foot_length() - d;
  Mat ds_Jtarget = Mat::Zero(4, nP);
  ds_Jtarget(2, Layout::d) = -1;

  // ---- end of the step (heel impact of foot 2), flat foot 1 -----------------------------
  State Se = empty_state(n);
  set_independent(Se, ss_.independent, Layout::q_ss, Layout::qd_ss);
  complete_state(b_, ss_, zero3, zero3J, guess_ss_, Se, true);
  {
    double x, y;
    Vec gx, gy;
    contact_row(Se, l2.heel, 0, x, gx);
    contact_row(Se, l2.heel, 1, y, gy);
    eq.add("heel 2 at x = d at the heel impact", x - d, gx - unit(Layout::d));
    eq.add("heel 2 on the ground at the heel impact", y, gy);
  }
  const Impact im2 = impact(b_, impact2_held_, Se);
  {
    // a transversal touchdown (gait_config.h): heel 2 comes down at least touchdown_speed
    Vec g;
    const double vy = vertical_velocity(Se, Se.qd, Se.Jqd, l2.heel, g);
    in.add("heel 2 comes down at least touchdown_speed at the heel impact",
           vy + cfg_.touchdown_speed, g);
  }
  {
    const int nl = b_.nloop();
    const double s = 1 / (b_.total_mass() * 1.0);  // N s per (kg m/s)
    for (int f = 0; f < 2; ++f) {  // heel 2, toe 1
      const int ix = nl + 2 * f, iy = ix + 1;
      const std::string who = f == 0 ? "heel 2" : "toe 1";
      // the two-sided cone implies the normal impulse >= 0 (no separate row: at a vanishing
      // impulse, the optimum's soft heel strike, three rows in two unknowns are dependent)
      for (int sg : {1, -1})
        in.add("impulse " + who + " in the friction cone (heel impact)",
               s * (sg * im2.impulse[ix] - mu * im2.impulse[iy]),
               s * (sg * im2.Jimpulse.row(ix) - mu * im2.Jimpulse.row(iy)).transpose());
    }
    Vec g;
    const double vy = vertical_velocity(Se, im2.qd_plus, im2.Jqd_plus, l1.heel, g);
    in.add("heel 1 takes off upward after the heel impact", -vy, -g);
    if (samples) {
      GaitImpact gi;
      gi.t = T;
      gi.what = "heel impact of foot 2 (foot 1 rolls onto its toe)";
      gi.q = Se.q;
      gi.qd_minus = Se.qd;
      gi.qd_plus = im2.qd_plus;
      gi.impulse_foot2 = im2.impulse.segment(nl, 2);
      gi.impulse_foot1 = im2.impulse.segment(nl + 2, 2);
      gi.takeoff_velocity = vy;
      ev.impacts.push_back(gi);
    }
  }
  // ---- swap of the legs: the start of this step ----------------------------------------
  Mat Sw = Mat::Zero(n, n);
  for (int c : {0, 1, 2}) Sw(c, c) = 1;
  auto swap_pair = [&](int a, int c) {
    Sw(a, c) = 1;
    Sw(c, a) = 1;
  };
  swap_pair(l1.hip, l2.hip);
  swap_pair(l1.knee, l2.knee);
  swap_pair(l1.ankle, l2.ankle);
  for (size_t i = 0; i < l1.passive.size(); ++i) swap_pair(l1.passive[i], l2.passive[i]);
  State S0 = empty_state(n);
  S0.q = Sw * Se.q;
  S0.q[0] -= d;
  S0.Jq = Sw * Se.Jq;
  S0.Jq(0, Layout::d) -= 1;
  S0.qd = Sw * im2.qd_plus;
  S0.Jqd = Sw * im2.Jqd_plus;

  // ---- end of the double support (toe impact of foot 1) ---------------------------------
  // The closure has several branches (ankle 2 with toe 2 pinned; the four-bar's assembly
  // modes): Newton starts from the step's start and follows the phase's nodes to its end, so
  // that the end state is on the branch the phase's samples are on.
  Vec gx, gw;
  gauss_legendre(cfg_.nodes, gx, gw);
  Vec tau(cfg_.nodes + 2), wt(cfg_.nodes + 2);
  tau << 0, gx, 1;
  wt << 0, gw, 0;
  State Sd = empty_state(n);
  set_independent(Sd, ds_.independent, Layout::q_ds, Layout::qd_ds);
  {
    Vec guess(static_cast<Eigen::Index>(ds_.dependent.size()));
    for (size_t i = 0; i < ds_.dependent.size(); ++i) guess[static_cast<Eigen::Index>(i)] = S0.q[ds_.dependent[i]];
    State Y = empty_state(n);
    for (Eigen::Index k = 0; k + 1 < tau.size(); ++k) {
      for (int c : ds_.independent)
        Y.q[c] = hermite(tau[k], S0.q[c], S0.qd[c], Sd.q[c], Sd.qd[c], Tds).q;
      complete_state(b_, ds_, ds_target, ds_Jtarget, guess, Y, false);
      for (size_t i = 0; i < ds_.dependent.size(); ++i) guess[static_cast<Eigen::Index>(i)] = Y.q[ds_.dependent[i]];
    }
    complete_state(b_, ds_, ds_target, ds_Jtarget, guess, Sd, true);
  }
  {
    double y;
    Vec gy;
    contact_row(Sd, l1.toe, 1, y, gy);
    eq.add("toe 1 on the ground at the toe impact", y, gy);
  }
  const Impact im1 = impact(b_, impact1_held_, Sd);
  {
    const int nl = b_.nloop();
    const double s = 1 / (b_.total_mass() * 1.0);
    const int hx = nl, hy = nl + 1, ty = nl + 2;
    in.add("normal impulse heel 1 >= 0 (toe impact; ZMP in the foot)", -s * im1.impulse[hy],
           -s * im1.Jimpulse.row(hy).transpose());
    in.add("normal impulse toe 1 >= 0 (toe impact; ZMP in the foot)", -s * im1.impulse[ty],
           -s * im1.Jimpulse.row(ty).transpose());
    for (int sg : {1, -1})
      in.add("impulse foot 1 in the friction cone (toe impact)",
             s * (sg * im1.impulse[hx] - mu * (im1.impulse[hy] + im1.impulse[ty])),
             s * (sg * im1.Jimpulse.row(hx) - mu * (im1.Jimpulse.row(hy) + im1.Jimpulse.row(ty)))
                     .transpose());
    Vec g;
    const double vy = vertical_velocity(Sd, im1.qd_plus, im1.Jqd_plus, l2.toe, g);
    in.add("toe 2 takes off upward after the toe impact", -vy, -g);
    if (samples) {
      GaitImpact gi;
      gi.t = Tds;
      gi.what = "toe impact of foot 1 (foot 2 takes off)";
      gi.q = Sd.q;
      gi.qd_minus = Sd.qd;
      gi.qd_plus = im1.qd_plus;
      gi.impulse_foot1 = Vec(2);
      gi.impulse_foot1 << im1.impulse[hx], im1.impulse[hy] + im1.impulse[ty];
      gi.impulse_foot2 = Vec::Zero(2);
      gi.takeoff_velocity = vy;
      ev.impacts.push_back(gi);
    }
  }
  in.add("single support lasts at least its minimum", (cfg_.min_single_support - Tss), -dTss);

  // ---- the two phases, sampled ---------------------------------------------------------
  ev.grad = Vec::Zero(nP);
  double total = 0;
  for (int ph = 0; ph < 2; ++ph) {
    const PhaseConstraints& pc = ph == 0 ? ds_ : ss_;
    const State& A = ph == 0 ? S0 : Sd;
    const Vec& Aqd = ph == 0 ? S0.qd : im1.qd_plus;
    const Mat& AJqd = ph == 0 ? S0.Jqd : im1.Jqd_plus;
    const State& Bst = ph == 0 ? Sd : Se;
    const double h = ph == 0 ? Tds : Tss;
    const Vec dh = ph == 0 ? unit(Layout::T_ds) : dTss;
    const Vec& target = ph == 0 ? ds_target : zero3;
    const Mat& Jtarget = ph == 0 ? ds_Jtarget : zero3J;
    Vec guess = ph == 0 ? Vec(guess_ds_) : Vec(guess_ss_);
    for (size_t i = 0; i < pc.dependent.size(); ++i) guess[static_cast<Eigen::Index>(i)] = A.q[pc.dependent[i]];
    const char* pname = ph == 0 ? "double support" : "flat foot";
    // the phase's state at tau (the independents on their cubics, the rest by the closure,
    // continued from `guess`); with rates false the positions only
    auto at_tau = [&](double t, bool rates) {
      State X = empty_state(n);
      for (int c : pc.independent) {
        const Hermite hm = hermite(t, A.q[c], Aqd[c], Bst.q[c], Bst.qd[c], h);
        Mat src(5, nP);
        src << A.Jq.row(c), AJqd.row(c), Bst.Jq.row(c), Bst.Jqd.row(c), dh.transpose();
        X.q[c] = hm.q;
        X.Jq.row(c) = hm.d.row(0) * src;
        if (!rates) continue;
        X.qd[c] = hm.qd;
        X.qdd[c] = hm.qdd;
        X.Jqd.row(c) = hm.d.row(1) * src;
        X.Jqdd.row(c) = hm.d.row(2) * src;
      }
      complete_state(b_, pc, target, Jtarget, guess, X, rates);
      for (size_t i = 0; i < pc.dependent.size(); ++i) guess[static_cast<Eigen::Index>(i)] = X.q[pc.dependent[i]];
      return X;
    };
    // the free foot points of the phase, each with the end (tau 0 or 1) where it is on the
    // ground by design, and its clearance margin at tau (gait_config.h: single support only)
    struct FreePoint {
      int contact;
      std::string who;
      double ground_tau;
    };
    const std::vector<FreePoint> free =
        ph == 0 ? std::vector<FreePoint>{{l1.toe, "toe 1", 1.0}, {l2.heel, "heel 2", 0.0}}
                : std::vector<FreePoint>{{l2.heel, "heel 2", 1.0}, {l2.toe, "toe 2", 0.0}};
    auto margin = [&](const FreePoint& f, double t) {
      if (ph == 0) return 0.0;
      return cfg_.clearance * std::min(1.0, std::abs(t - f.ground_tau) / cfg_.clearance_ramp);
    };
    auto clear_of_ground = [&](const State& X, const FreePoint& f, double t,
                               const std::string& at) {
      double y;
      Vec gy;
      contact_row(X, f.contact, 1, y, gy);
      in.add(f.who + " not below the ground" + at, margin(f, t) - y, -gy);
    };
    double acc = 0;
    for (Eigen::Index k = 0; k < tau.size(); ++k) {
      const State X = at_tau(tau[k], true);
      // the phase's last node is its end state, which the impact took: on another branch of
      // the closure (the flat foot's end is solved from a fixed start), the step is
      // inconsistent and not evaluated
      if (k == tau.size() - 1 && (X.q - Bst.q).lpNorm<Eigen::Infinity>() > 1e-7)
        throw std::runtime_error(b_.name() + std::string(": the ") + pname +
                                 " ends on another branch of the closure than its samples");
      const Efforts e = inverse_dynamics(b_, pc.held, X);
      const double uu = e.u.squaredNorm();
      acc += h * wt[k] * uu;
      ev.grad += wt[k] * (uu * dh + 2 * h * (e.Ju.transpose() * e.u));
      const std::string at = std::string(" (") + pname + ", tau " + std::to_string(tau[k]) + ")";
      const int nl = b_.nloop();
      const double sf = 1 / mg;
      // ground reactions: per foot, normal >= 0 at each point, total in the cone
      auto foot = [&](const std::vector<int>& xs, const std::vector<int>& ys, const std::string& who) {
        double fx = 0, fy = 0;
        Vec gfx = Vec::Zero(nP), gfy = Vec::Zero(nP);
        for (int r : xs) {
          fx += e.lambda[nl + r];
          gfx += e.Jlambda.row(nl + r).transpose();
        }
        for (int r : ys) {
          // one held normal row: the two-sided cone |fx| <= mu fy implies fy >= 0, and the
          // three rows together are linearly dependent where the reaction vanishes (the
          // cone's apex), which breaks the constraint qualification IPOPT relies on
          if (ys.size() > 1)
            in.add("normal force " + who + " >= 0" + at, -sf * e.lambda[nl + r],
                   -sf * e.Jlambda.row(nl + r).transpose());
          fy += e.lambda[nl + r];
          gfy += e.Jlambda.row(nl + r).transpose();
        }
        for (int sg : {1, -1})
          in.add("ground reaction " + who + " in the friction cone" + at,
                 sf * (sg * fx - mu * fy), sf * (sg * gfx - mu * gfy));
      };
      if (ph == 0) {
        foot({0}, {1}, "heel 1");
        foot({2}, {3}, "toe 2");
      } else {
        foot({0}, {1, 2}, "foot 1");
      }
      // free points above the ground
      for (const FreePoint& f : free) {
        const int c = f.contact;
        // where the equalities already put the point on the ground, the row would be a
        // combination of them (toe 1 at the end of the double support, and again at the start
        // of the flat foot through the flat foot's closure; heel 2 at the heel impact, and at
        // the start of the double support, where it is the previous step's flat heel 1): an
        // inequality in the span of the equalities leaves the interior point method no
        // interior and its multipliers undetermined
        const bool on_ground = (ph == 0 && k == 0 && c == l2.heel) ||
                               (ph == 0 && k == tau.size() - 1 && c == l1.toe) ||
                               (ph == 1 && k == 0 && c == l2.toe) ||
                               (ph == 1 && k == tau.size() - 1 && c == l2.heel);
        if (on_ground) continue;
        clear_of_ground(X, f, tau[k], at);
      }
      // joint stops
      auto stop = [&](const std::string& who, double val, const Vec& g, double lo, double hi) {
        in.add(who + " below its upper stop" + at, val - hi, g);
        in.add(who + " above its lower stop" + at, lo - val, -g);
      };
      stop("trunk pitch", X.q[2], X.Jq.row(2).transpose(), cfg_.trunk_min, cfg_.trunk_max);
      for (int li = 0; li < 2; ++li) {
        const Leg& l = b_.leg(li);
        const std::string s = " " + std::to_string(li + 1);
        stop("hip" + s, X.q[l.hip], X.Jq.row(l.hip).transpose(), cfg_.hip_min, cfg_.hip_max);
        double knee = X.q[l.knee];
        Vec gk = X.Jq.row(l.knee).transpose();
        if (!l.passive.empty()) {
          knee += X.q[l.passive[0]];
          gk += X.Jq.row(l.passive[0]).transpose();
        }
        stop("knee" + s, knee, gk, cfg_.knee_min, cfg_.knee_max);
        stop("ankle" + s, X.q[l.ankle], X.Jq.row(l.ankle).transpose(), cfg_.ankle_min,
             cfg_.ankle_max);
      }
      // torque-velocity template |u| <= u_max (1 - |w| / w_max), as four linear rows
      const std::vector<int>& act = b_.actuated();
      const double slope = cfg_.torque_max / cfg_.speed_max;
      for (size_t j = 0; j < act.size(); ++j) {
        const Eigen::Index jj = static_cast<Eigen::Index>(j);
        for (int s1 : {1, -1})
          for (int s2 : {1, -1})
            in.add("torque-velocity template of " + b_.q_names()[act[j]] + at,
                   (s1 * e.u[jj] + s2 * slope * X.qd[act[j]] - cfg_.torque_max) / cfg_.torque_max,
                   (s1 * e.Ju.row(jj).transpose() + s2 * slope * X.Jqd.row(act[j]).transpose()) /
                       cfg_.torque_max);
      }
      if (samples) {
        GaitSample gs;
        gs.t = (ph == 0 ? 0 : Tds) + tau[k] * h;
        gs.phase = ph;
        gs.q = X.q;
        gs.qd = X.qd;
        gs.qdd = X.qdd;
        gs.u = e.u;
        gs.ground = Vec::Zero(4);
        const Mat cp = b_.contact_positions(X.q);
        double num = 0, den = 0;
        for (size_t r = 0; r < pc.held.size(); ++r) {
          const auto [c, axis] = pc.held[r];
          const int footi = (c == l1.heel || c == l1.toe) ? 0 : 1;
          gs.ground[2 * footi + axis] += e.lambda[nl + static_cast<Eigen::Index>(r)];
          if (axis == 1) {
            num += cp(c, 0) * e.lambda[nl + static_cast<Eigen::Index>(r)];
            den += e.lambda[nl + static_cast<Eigen::Index>(r)];
          }
        }
        gs.zmp = num / den;
        ev.samples.push_back(gs);
      }
      // the free points at check instants between this node and the next (positions only):
      // no two checked instants more than clearance_spacing apart
      if (k + 1 < tau.size()) {
        const double gap = tau[k + 1] - tau[k];
        const int pieces = static_cast<int>(std::ceil(gap / cfg_.clearance_spacing - 1e-9));
        for (int j = 1; j < pieces; ++j) {
          const double tc = tau[k] + gap * j / pieces;
          const State C = at_tau(tc, false);
          const std::string atc = std::string(" (") + pname + ", between the nodes, tau " +
                                  std::to_string(tc) + ")";
          for (const FreePoint& f : free) clear_of_ground(C, f, tc, atc);
        }
      }
    }
    ev.phase_criterion[ph] = acc / d;
    total += acc;
  }
  ev.criterion = total / d;
  ev.grad = ev.grad / d - (total / (d * d)) * unit(Layout::d);
  eq.finish(ev.eq, ev.Jeq, ev.eq_names);
  in.finish(ev.in, ev.Jin, ev.in_names);
  return ev;
}

NlpProblem GaitProblem::nlp() const {
  struct Cache {
    Vec x;
    GaitEvaluation ev;
  };
  auto cache = std::make_shared<Cache>();
  auto at = [this, cache](const Vec& x) -> const GaitEvaluation& {
    if (cache->x.size() != x.size() || cache->x != x) {
      cache->ev = evaluate(x, true);
      cache->x = x;
    }
    return cache->ev;
  };
  const GaitEvaluation probe = evaluate(heuristic_start(0.4), true);
  NlpProblem p;
  p.n = nP;
  // SLSQP is not scale-free: the criterion is passed in units of kObjectiveScale
  p.objective = [at](const Vec& x, Vec* g) {
    const GaitEvaluation& e = at(x);
    if (g) *g = e.grad / kObjectiveScale;
    return e.criterion / kObjectiveScale;
  };
  p.n_eq = static_cast<int>(probe.eq.size());
  p.equality = [at](const Vec& x, Vec& c, Mat* J) {
    const GaitEvaluation& e = at(x);
    c = e.eq;
    if (J) *J = e.Jeq;
  };
  p.n_ineq = static_cast<int>(probe.in.size());
  p.inequality = [at](const Vec& x, Vec& c, Mat* J) {
    const GaitEvaluation& e = at(x);
    c = e.in;
    if (J) *J = e.Jin;
  };
  p.lower = lower();
  p.upper = upper();
  return p;
}

Vec GaitProblem::heuristic_start(double d) const {
  const int n = b_.n();
  const Leg &l1 = b_.leg(0), &l2 = b_.leg(1);
  const double T = d / cfg_.speed, Tds = 0.15 * T, Tss = T - Tds;
  // a pose: foot 1 flat at the origin, foot 2's point `c2` at `x2` on the ground; the swing
  // foot's angle and the trunk pitch set by adjusting the ankles
  // the four-bar's knee turns about twice its motor angle alpha near extension
  const double ks = b_.four_bar() ? 0.5 : 1.0;
  auto pose = [&](double hip1, double knee1, double hip2, double knee2, int c2, double x2,
                  double foot2) {
    knee1 *= ks;
    knee2 *= ks;
    PhaseConstraints pc;
    pc.held = ss_.held;
    pc.held.push_back({c2, 0});
    pc.held.push_back({c2, 1});
    pc.independent = {l1.hip, l1.knee, l1.ankle, l2.ankle};
    pc.dependent = ss_.dependent;
    pc.dependent.push_back(l2.hip);
    pc.dependent.push_back(l2.knee);
    State s = empty_state(n);
    s.q[l1.hip] = hip1;
    s.q[l1.knee] = knee1;
    s.q[l1.ankle] = -hip1 - knee1;
    s.q[l2.ankle] = 0;
    Vec guess = Vec::Zero(static_cast<Eigen::Index>(pc.dependent.size()));
    guess[1] = 0.8;
    guess[guess.size() - 2] = hip2;
    guess[guess.size() - 1] = knee2;
    Vec target = Vec::Zero(5);
    target[3] = x2;
    complete_state(b_, pc, target, Mat::Zero(5, nP), guess, s, false);
    // then turn the stance ankle until the trunk is upright and the other ankle towards the
    // wanted foot pitch, as far as the leg reaches
    for (int it = 0; it < 8; ++it) {
      State t = s;
      for (size_t i = 0; i < pc.dependent.size(); ++i) guess[static_cast<Eigen::Index>(i)] = s.q[pc.dependent[i]];
      t.q[l1.ankle] += s.q[2];
      t.q[l2.ankle] += 0.5 * (foot2 - b_.foot_angle(1, s.q));
      try {
        complete_state(b_, pc, target, Mat::Zero(5, nP), guess, t, false);
      } catch (const std::runtime_error&) {
        break;
      }
      s = t;
    }
    return s.q;
  };
  // end of the step: foot 2 on its heel at d, toe up
  const Vec qss = pose(-0.3, -0.15, 0.3, -0.2, l2.heel, d, 0.15);
  // start of the step: qss with the legs swapped
  Vec q0 = qss;
  auto sw = [&](int a, int c) { std::swap(q0[a], q0[c]); };
  sw(l1.hip, l2.hip);
  sw(l1.knee, l2.knee);
  sw(l1.ankle, l2.ankle);
  for (size_t i = 0; i < l1.passive.size(); ++i) sw(l1.passive[i], l2.passive[i]);
  // end of the double support: close to its start (a double support is short), foot 1
  // flattened, foot 2 on its toe behind with its heel up
  const Vec qds = pose(q0[l1.hip] - 0.05, q0[l1.knee] / ks, q0[l2.hip], q0[l2.knee] / ks, l2.toe,
                       b_.foot_length() - d, -0.1);
  Vec P(nP);
  P[Layout::d] = d;
  P[Layout::T_ds] = Tds;
  for (int i = 0; i < Layout::n_ds; ++i) {
    const int c = ds_.independent[static_cast<size_t>(i)];
    P[Layout::q_ds + i] = qds[c];
    P[Layout::qd_ds + i] = (qds[c] - q0[c]) / Tds;
  }
  for (int i = 0; i < Layout::n_ss; ++i) {
    const int c = ss_.independent[static_cast<size_t>(i)];
    P[Layout::q_ss + i] = qss[c];
    P[Layout::qd_ss + i] = (qss[c] - qds[c]) / Tss;
  }
  return P;
}

}  // namespace sinew::biped
