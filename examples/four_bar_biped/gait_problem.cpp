#include "examples/four_bar_biped/gait_problem.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "examples/four_bar_biped/parametrisation.h"
#include "examples/four_bar_biped/toe_phase.h"

namespace sinew::biped {

namespace {

constexpr double kObjectiveScale = 1e4;  // N^2 m s
// a free point's "end where it is on the ground" that never comes: the full clearance margin
constexpr double kNever = -1e9;
// the toe phase's rows in units of these (kg m^2 / s squared, kg m^2)
constexpr double kMomentumScale = 100, kInertiaScale = 10;

// Rows of g(P) <= 0 (or = 0) with their gradients, and names for the reports.
struct Rows {
  int nP = 0;  // columns: the number of variables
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

Vec unit_vector(int i, int nP) {
  Vec e = Vec::Zero(nP);
  e[i] = 1;
  return e;
}

State zero_state(int n, int nP) {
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
  // the toe phase: foot 1 pinned at its toe; the six actuated coordinates and the trunk pitch
  // prescribed (the stance foot's angle follows), the base position and the knee loops solved
  toe_.held = {{l1.toe, 0}, {l1.toe, 1}};
  toe_.independent = b.actuated();
  toe_.independent.push_back(2);
  toe_.dependent = {0, 1};
  for (const Leg* l : {&l1, &l2})
    for (int c : l->passive) toe_.dependent.push_back(c);
  impact1_held_ = ss_.held;
  impact2_held_ = {{l2.heel, 0}, {l2.heel, 1}, {l1.toe, 0}, {l1.toe, 1}};
  guess_ds_ = Vec::Zero(static_cast<Eigen::Index>(ds_.dependent.size()));
  guess_ss_ = Vec::Zero(static_cast<Eigen::Index>(ss_.dependent.size()));
  guess_ds_[1] = guess_ss_[1] = 0.8;
}

int GaitProblem::size() const { return cfg_.toe_phase ? ToeLayout::size : Layout::size; }

Vec GaitProblem::lower() const {
  Vec lo = Vec::Constant(size(), -3.0);
  lo.segment(Layout::qd_ds, Layout::n_ds).setConstant(-cfg_.speed_max);
  lo.segment(Layout::qd_ss, Layout::n_ss).setConstant(-cfg_.speed_max);
  lo[Layout::d] = 0.1;
  lo[Layout::T_ds] = cfg_.min_double_support;
  if (cfg_.toe_phase) {
    lo.segment(ToeLayout::qd_ff, Layout::n_ss).setConstant(-cfg_.speed_max);
    lo[ToeLayout::sdot0] = 0.1;
  }
  return lo;
}

Vec GaitProblem::upper() const {
  Vec hi = Vec::Constant(size(), 3.0);
  hi.segment(Layout::qd_ds, Layout::n_ds).setConstant(cfg_.speed_max);
  hi.segment(Layout::qd_ss, Layout::n_ss).setConstant(cfg_.speed_max);
  hi[Layout::d] = 0.9;
  hi[Layout::T_ds] = 1.0;
  if (cfg_.toe_phase) {
    hi.segment(ToeLayout::qd_ff, Layout::n_ss).setConstant(cfg_.speed_max);
    hi[ToeLayout::sdot0] = 50;
  }
  return hi;
}

GaitEvaluation GaitProblem::evaluate(const Vec& P, bool derivatives, bool samples) const {
  (void)derivatives;  // the Jacobians are carried along anyway: they cost little here
  const int n = b_.n();
  const Leg &l1 = b_.leg(0), &l2 = b_.leg(1);
  const double v = cfg_.speed, mu = cfg_.friction, mg = b_.total_mass() * 9.81;
  const int nP = size();
  if (P.size() != nP)
    throw std::invalid_argument("GaitProblem::evaluate: P has " + std::to_string(P.size()) +
                                " entries, the problem " + std::to_string(nP));
  const bool toe = cfg_.toe_phase;
  auto unit = [nP](int i) { return unit_vector(i, nP); };
  auto empty_state = [nP](int nn) { return zero_state(nn, nP); };
  // Tss: the single support (flat foot, and the toe phase when there is one)
  const double d = P[Layout::d], Tds = P[Layout::T_ds], T = d / v, Tss = T - Tds;
  const Vec dTss = unit(Layout::d) / v - unit(Layout::T_ds);
  GaitEvaluation ev;
  ev.d = d;
  ev.T = T;
  ev.T_ds = Tds;
  Rows eq, in;
  eq.nP = in.nP = nP;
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

  Vec gx, gw;
  gauss_legendre(cfg_.nodes, gx, gw);

  // ---- the toe phase (GaitConfig::toe_phase): s in [0, 1], foot 1 pinned at its toe -------
  // Its points s = 0, the Gauss nodes, 1: the 7 prescribed coordinates on their quartics
  // (toe_phase.h), the rest by the closure continued along s from the flat foot's end; then
  // I(s), sigmadot(s), V(s_k) by the Gauss integration matrix, sdot from eq 28 and the
  // duration int ds / sdot by the Gauss rule.
  const int nt = cfg_.nodes + 2;
  Vec stoe(nt);
  stoe << 0, gx, 1;
  State Sf = empty_state(n);               // end of the flat foot
  std::vector<State> Xs;                   // q, dq/ds, d2q/ds2 at stoe
  std::vector<PivotInertia> Is;
  std::vector<double> sdot(static_cast<size_t>(nt), 0.0), Q(static_cast<size_t>(nt), 0.0);
  std::vector<Vec> dsdot(static_cast<size_t>(nt), Vec::Zero(nP)),
      dQ(static_cast<size_t>(nt), Vec::Zero(nP));
  double Ttoe = 0, toe_sign = 1;
  Vec dTtoe = Vec::Zero(nP);
  const Eigen::Vector2d pivot(b_.foot_length(), 0.0);  // toe 1 of the flat foot 1
  const Vec pivot_target = pivot;
  const Mat pivot_Jtarget = Mat::Zero(2, nP);
  // the quartic's five conditions and their Jacobians for the i-th prescribed coordinate
  std::vector<Eigen::Matrix<double, 5, 1>> qc;
  std::vector<Mat> qcJ;
  auto toe_at = [&](double s, bool rates, Vec& guess) {
    State X = empty_state(n);
    const Eigen::Matrix<double, 3, 5> B = quartic_basis(s);
    for (size_t i = 0; i < toe_.independent.size(); ++i) {
      const int c = toe_.independent[i];
      X.q[c] = B.row(0).dot(qc[i]);
      X.Jq.row(c) = B.row(0) * qcJ[i];
      if (!rates) continue;
      X.qd[c] = B.row(1).dot(qc[i]);
      X.qdd[c] = B.row(2).dot(qc[i]);
      X.Jqd.row(c) = B.row(1) * qcJ[i];
      X.Jqdd.row(c) = B.row(2) * qcJ[i];
    }
    complete_state(b_, toe_, pivot_target, pivot_Jtarget, guess, X, rates);
    for (size_t i = 0; i < toe_.dependent.size(); ++i)
      guess[static_cast<Eigen::Index>(i)] = X.q[toe_.dependent[i]];
    return X;
  };
  if (toe) {
    set_independent(Sf, ss_.independent, ToeLayout::q_ff, ToeLayout::qd_ff);
    complete_state(b_, ss_, zero3, zero3J, guess_ss_, Sf, true);
    const double s0 = P[ToeLayout::sdot0];
    for (size_t i = 0; i < toe_.independent.size(); ++i) {
      const int c = toe_.independent[i], j = static_cast<int>(i);
      const int end_q = j < Layout::n_ss ? Layout::q_ss + j : ToeLayout::pitch_end;
      const int end_qs = j < Layout::n_ss ? Layout::qd_ss + j : ToeLayout::dpitch_end;
      Eigen::Matrix<double, 5, 1> cond;
      cond << Sf.q[c], Sf.qd[c] / s0, P[ToeLayout::mid + j], P[end_q], P[end_qs];
      Mat J(5, nP);
      J.row(0) = Sf.Jq.row(c);
      J.row(1) = Sf.Jqd.row(c) / s0 - (Sf.qd[c] / (s0 * s0)) * unit(ToeLayout::sdot0).transpose();
      J.row(2) = unit(ToeLayout::mid + j).transpose();
      J.row(3) = unit(end_q).transpose();
      J.row(4) = unit(end_qs).transpose();
      qc.push_back(cond);
      qcJ.push_back(J);
    }
    Vec guess(static_cast<Eigen::Index>(toe_.dependent.size()));
    for (size_t i = 0; i < toe_.dependent.size(); ++i)
      guess[static_cast<Eigen::Index>(i)] = Sf.q[toe_.dependent[i]];
    for (int k = 0; k < nt; ++k) {
      Xs.push_back(toe_at(stoe[k], true, guess));
      Is.push_back(pivot_inertia(b_, Xs.back(), pivot));
    }
    if ((Xs[0].q - Sf.q).lpNorm<Eigen::Infinity>() > 1e-7)
      throw std::runtime_error(b_.name() + ": the toe phase starts on another branch of the "
                               "closure than the flat foot ends");
    toe_sign = Is[0].I > 0 ? 1 : -1;
    // V at the nodes and at s = 1 from the integrand I sigmadot at the nodes
    const Mat A = integration_matrix(gx, stoe.tail(nt - 1));
    const double sigma0 = Is[0].I * s0;
    const Vec dsigma0 = Is[0].dI * s0 + Is[0].I * unit(ToeLayout::sdot0);
    sdot[0] = s0;
    dsdot[0] = unit(ToeLayout::sdot0);
    Q[0] = sigma0 * sigma0;
    dQ[0] = 2 * sigma0 * dsigma0;
    for (int k = 1; k < nt; ++k) {
      double V = 0;
      Vec dV = Vec::Zero(nP);
      for (int j = 0; j < cfg_.nodes; ++j) {
        const PivotInertia& pj = Is[static_cast<size_t>(j + 1)];
        V -= A(k - 1, j) * pj.I * pj.moment;
        dV -= A(k - 1, j) * (pj.dI * pj.moment + pj.I * pj.dmoment);
      }
      const size_t kk = static_cast<size_t>(k);
      Q[kk] = sigma0 * sigma0 - 2 * V;
      dQ[kk] = 2 * sigma0 * dsigma0 - 2 * dV;
      const double I = Is[kk].I;
      if (!(toe_sign * I > 0))
        throw std::runtime_error(b_.name() + ": I(s) changes sign in the toe phase (s = " +
                                 std::to_string(stoe[k]) + ")");
      if (!(Q[kk] > 0))
        throw std::runtime_error(b_.name() + ": the walker does not reach s = 1 in the toe "
                                 "phase (sigma^2 < 0 at s = " + std::to_string(stoe[k]) + ")");
      const double root = std::sqrt(Q[kk]);
      sdot[kk] = root / (toe_sign * I);
      dsdot[kk] = dQ[kk] / (2 * root * toe_sign * I) - (sdot[kk] / I) * Is[kk].dI;
    }
    for (int j = 0; j < cfg_.nodes; ++j) {
      const size_t kk = static_cast<size_t>(j + 1);
      Ttoe += gw[j] / sdot[kk];
      dTtoe -= (gw[j] / (sdot[kk] * sdot[kk])) * dsdot[kk];
    }
  }
  // the flat foot's duration: the rest of the single support
  const double Tff = Tss - Ttoe;
  const Vec dTff = dTss - dTtoe;
  ev.T_ff = Tff;
  ev.T_toe = Ttoe;

  // ---- end of the step (heel impact of foot 2): foot 1 flat, or on its toe ----------------
  State Se = empty_state(n);
  if (toe) {
    const State& X = Xs.back();
    const double s1 = sdot.back();
    Se.q = X.q;
    Se.Jq = X.Jq;
    Se.qd = X.qd * s1;
    Se.Jqd = X.Jqd * s1 + X.qd * dsdot.back().transpose();
  } else {
    set_independent(Se, ss_.independent, Layout::q_ss, Layout::qd_ss);
    complete_state(b_, ss_, zero3, zero3J, guess_ss_, Se, true);
  }
  ev.foot_angle_end = b_.foot_angle(0, Se.q);
  if (toe && std::isfinite(cfg_.toe_foot_angle_max)) {
    Vec g = Vec::Zero(nP);
    for (int c : l1.chain) g += Se.Jq.row(c).transpose();
    in.add("stance foot turned at least to its angle at the heel impact",
           ev.foot_angle_end - cfg_.toe_foot_angle_max, g);
  }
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
    // on its toe (toe phase) heel 1 is in the air already
    if (!toe) in.add("heel 1 takes off upward after the heel impact", -vy, -g);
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
  if (toe)
    in.add("flat foot lasts at least its minimum", cfg_.min_single_support - Tff, -dTff);
  else
    in.add("single support lasts at least its minimum", cfg_.min_single_support - Tss, -dTss);

  // joint stops at a state X
  auto joint_stops = [&](const State& X, const std::string& at) {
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
  };
  // torque-velocity template |u| <= u_max (1 - |w| / w_max), as four linear rows; qd: the
  // rates (n) with their Jacobian
  auto torque_template = [&](const Vec& u, const Mat& Ju, const Vec& qd, const Mat& Jqd,
                             const std::string& at) {
    const std::vector<int>& act = b_.actuated();
    const double slope = cfg_.torque_max / cfg_.speed_max;
    for (size_t j = 0; j < act.size(); ++j) {
      const Eigen::Index jj = static_cast<Eigen::Index>(j);
      for (int s1 : {1, -1})
        for (int s2 : {1, -1})
          in.add("torque-velocity template of " + b_.q_names()[act[j]] + at,
                 (s1 * u[jj] + s2 * slope * qd[act[j]] - cfg_.torque_max) / cfg_.torque_max,
                 (s1 * Ju.row(jj).transpose() + s2 * slope * Jqd.row(act[j]).transpose()) /
                     cfg_.torque_max);
    }
  };

  // ---- the two phases, sampled ---------------------------------------------------------
  ev.grad = Vec::Zero(nP);
  double total = 0;
  for (int ph = 0; ph < 2; ++ph) {
    const PhaseConstraints& pc = ph == 0 ? ds_ : ss_;
    const State& A = ph == 0 ? S0 : Sd;
    const Vec& Aqd = ph == 0 ? S0.qd : im1.qd_plus;
    const Mat& AJqd = ph == 0 ? S0.Jqd : im1.Jqd_plus;
    const State& Bst = ph == 0 ? Sd : toe ? Sf : Se;
    const double h = ph == 0 ? Tds : Tff;
    const Vec dh = ph == 0 ? unit(Layout::T_ds) : dTff;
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
                : std::vector<FreePoint>{{l2.heel, "heel 2", toe ? kNever : 1.0},
                                         {l2.toe, "toe 2", 0.0}};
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
        // (with the toe phase, heel 2 is in the air at the flat foot's end, and the previous
        // step's heel 1 at the start of the double support)
        const bool on_ground = (ph == 0 && k == 0 && c == l2.heel && !toe) ||
                               (ph == 0 && k == tau.size() - 1 && c == l1.toe) ||
                               (ph == 1 && k == 0 && c == l2.toe) ||
                               (ph == 1 && k == tau.size() - 1 && c == l2.heel && !toe);
        if (on_ground) continue;
        clear_of_ground(X, f, tau[k], at);
      }
      joint_stops(X, at);
      torque_template(e.u, e.Ju, X.qd, X.Jqd, at);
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
  // ---- the toe phase, sampled at s = 0, its Gauss nodes and s = 1 ------------------------
  if (toe) {
    const int nl = b_.nloop();
    const double sf = 1 / mg;
    const double t0 = Tds + Tff;
    double acc = 0;
    // time since the phase start at the points (samples only): int_0^s ds / sdot
    Vec inv_sdot(cfg_.nodes);
    for (int j = 0; j < cfg_.nodes; ++j) inv_sdot[j] = 1 / sdot[static_cast<size_t>(j + 1)];
    const Vec tk = integration_matrix(gx, stoe) * inv_sdot;
    // the free points: heel 2 on the ground at s = 1 (the margin ramps from there), toe 2 in
    // the air since the toe impact, heel 1 leaving the ground at s = 0 (no margin)
    struct ToeFree {
      int contact;
      std::string who;
      double ground_s, margin;
    };
    const std::vector<ToeFree> free = {{l2.heel, "heel 2", 1.0, cfg_.clearance},
                                       {l2.toe, "toe 2", kNever, cfg_.clearance},
                                       {l1.heel, "heel 1", 0.0, 0.0}};
    auto clear_of_ground = [&](const State& X, const ToeFree& f, double s,
                               const std::string& at) {
      double y;
      Vec gy;
      contact_row(X, f.contact, 1, y, gy);
      const double m = f.margin * std::min(1.0, std::abs(s - f.ground_s) / cfg_.clearance_ramp);
      in.add(f.who + " not below the ground" + at, m - y, -gy);
    };
    for (int k = 0; k < nt; ++k) {
      const size_t kk = static_cast<size_t>(k);
      const State& X = Xs[kk];
      const ToeEfforts e = toe_inverse_dynamics(b_, toe_.held, X, sdot[kk], dsdot[kk]);
      const double uu = e.u.squaredNorm();
      if (k >= 1 && k <= cfg_.nodes) {  // int u^T u dt = int u^T u / sdot ds
        const double w = gw[k - 1], sd = sdot[kk];
        acc += w * uu / sd;
        ev.grad += w * (2 * (e.Ju.transpose() * e.u) / sd - (uu / (sd * sd)) * dsdot[kk]);
      }
      const std::string at = " (toe phase, s " + std::to_string(stoe[k]) + ")";
      // the walker reaches s = 1 (eq 28's radicand) and I(s) keeps its sign
      if (k >= 1)
        in.add("toe phase moves on: sigma^2 >= its minimum" + at,
               (cfg_.toe_min_momentum * cfg_.toe_min_momentum - Q[kk]) / kMomentumScale,
               -dQ[kk] / kMomentumScale);
      in.add("I(s) keeps its sign" + at,
             (cfg_.toe_min_inertia - toe_sign * Is[kk].I) / kInertiaScale,
             -toe_sign * Is[kk].dI / kInertiaScale);
      // the pin's reaction in the friction cone (the two rows imply a positive normal force)
      for (int sg : {1, -1})
        in.add("ground reaction toe 1 in the friction cone" + at,
               sf * (sg * e.lambda[nl] - mu * e.lambda[nl + 1]),
               sf * (sg * e.Jlambda.row(nl) - mu * e.Jlambda.row(nl + 1)).transpose());
      // at s = 0 the positions are the flat foot's end, whose rows are there already
      if (k >= 1) {
        for (const ToeFree& f : free)
          if (!(k == nt - 1 && f.contact == l2.heel)) clear_of_ground(X, f, stoe[k], at);
        joint_stops(X, at);
      }
      const Vec qd = X.qd * sdot[kk];
      const Mat Jqd = X.Jqd * sdot[kk] + X.qd * dsdot[kk].transpose();
      torque_template(e.u, e.Ju, qd, Jqd, at);
      if (samples) {
        GaitSample gs;
        gs.t = t0 + tk[k];
        gs.phase = 2;
        gs.q = X.q;
        gs.qd = qd;
        gs.qdd = X.qdd * (sdot[kk] * sdot[kk]) + X.qd * e.sddot;
        gs.u = e.u;
        gs.ground = Vec::Zero(4);
        gs.ground[0] = e.lambda[nl];
        gs.ground[1] = e.lambda[nl + 1];
        gs.zmp = pivot.x();
        gs.s = stoe[k];
        gs.sdot = sdot[kk];
        gs.sddot = e.sddot;
        ev.samples.push_back(gs);
      }
      // the free points at check instants between this point and the next (positions only)
      if (k + 1 < nt) {
        const double gap = stoe[k + 1] - stoe[k];
        const int pieces = static_cast<int>(std::ceil(gap / cfg_.clearance_spacing - 1e-9));
        Vec guess(static_cast<Eigen::Index>(toe_.dependent.size()));
        for (size_t i = 0; i < toe_.dependent.size(); ++i)
          guess[static_cast<Eigen::Index>(i)] = X.q[toe_.dependent[i]];
        for (int j = 1; j < pieces; ++j) {
          const double sc = stoe[k] + gap * j / pieces;
          const State C = toe_at(sc, false, guess);
          const std::string atc = " (toe phase, between the nodes, s " + std::to_string(sc) + ")";
          for (const ToeFree& f : free) clear_of_ground(C, f, sc, atc);
        }
      }
    }
    ev.phase_criterion[2] = acc / d;
    total += acc;
  }
  ev.criterion = total / d;
  ev.grad = ev.grad / d - (total / (d * d)) * unit(Layout::d);
  eq.finish(ev.eq, ev.Jeq, ev.eq_names);
  in.finish(ev.in, ev.Jin, ev.in_names);
  return ev;
}

NlpProblem GaitProblem::nlp(const Vec& probe_at) const {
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
  // the number of rows does not depend on P: any point that evaluates gives it
  const GaitEvaluation probe = evaluate(probe_at.size() ? probe_at : heuristic_start(0.4), true);
  NlpProblem p;
  p.n = size();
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
  if (cfg_.toe_phase) {
    GaitConfig flat = cfg_;
    flat.toe_phase = false;
    return with_toe_phase(GaitProblem(b_, flat).heuristic_start(d));
  }
  const int nP = Layout::size;
  auto empty_state = [](int nn) { return zero_state(nn, nP); };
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


Vec GaitProblem::with_toe_phase(const Vec& P24, double toe_share, double foot_angle) const {
  if (P24.size() != Layout::size)
    throw std::invalid_argument("GaitProblem::with_toe_phase: a step without the toe phase (" +
                                std::to_string(Layout::size) + " variables) is extended, not " +
                                std::to_string(P24.size()));
  const int n = b_.n();
  const Leg &l1 = b_.leg(0), &l2 = b_.leg(1);
  GaitConfig flat = cfg_;
  flat.toe_phase = false;
  const GaitEvaluation ev = GaitProblem(b_, flat).evaluate(P24, false, true);
  const GaitImpact *toe_im = nullptr, *heel_im = nullptr;
  for (const GaitImpact& im : ev.impacts) (im.t == ev.T ? heel_im : toe_im) = &im;
  const double Tss = ev.T - ev.T_ds, Ttoe = toe_share * Tss;
  Vec P = Vec::Zero(ToeLayout::size);
  P.head(Layout::size) = P24;
  // the flat foot ends where the step's flat foot was at T_ds + (1 - toe_share) Tss
  State Sf = zero_state(n, 0);
  for (int i = 0; i < Layout::n_ss; ++i) {
    const int c = ss_.independent[static_cast<size_t>(i)];
    const Hermite h = hermite(1 - toe_share, toe_im->q[c], toe_im->qd_plus[c], heel_im->q[c],
                              heel_im->qd_minus[c], Tss);
    P[ToeLayout::q_ff + i] = Sf.q[c] = h.q;
    P[ToeLayout::qd_ff + i] = Sf.qd[c] = h.qd;
  }
  complete_state(b_, ss_, Vec::Zero(3), Mat(3, 0), guess_ss_, Sf, false);
  // the heel impact: the step's pose with foot 1 turned about its toe towards foot_angle by
  // its ankle, heel 2 kept at (d, 0) by the swing hip and the stance knee (the swing leg is
  // nearly stretched at its heel strike)
  PhaseConstraints pc;
  pc.held = {{l1.toe, 0}, {l1.toe, 1}, {l2.heel, 0}, {l2.heel, 1}};
  pc.independent = {2, l1.hip, l2.knee, l1.ankle, l2.ankle};
  pc.dependent = {0, 1};
  for (const Leg* l : {&l1, &l2})
    for (int c : l->passive) pc.dependent.push_back(c);
  pc.dependent.push_back(l2.hip);
  pc.dependent.push_back(l1.knee);
  Vec target(4);
  target << b_.foot_length(), 0, P24[Layout::d], 0;
  State Y = zero_state(n, 0);
  Y.q = heel_im->q;
  const int steps = 8;
  for (int k = 0; k < 4 * steps && b_.foot_angle(0, Y.q) > foot_angle; ++k) {
    State Z = Y;
    Z.q[l1.ankle] += foot_angle / steps;
    Vec guess(static_cast<Eigen::Index>(pc.dependent.size()));
    for (size_t i = 0; i < pc.dependent.size(); ++i)
      guess[static_cast<Eigen::Index>(i)] = Y.q[pc.dependent[i]];
    try {
      complete_state(b_, pc, target, Mat(4, 0), guess, Z, false);
    } catch (const std::runtime_error&) {
      break;  // as far as the swing leg reaches
    }
    Y = Z;
  }
  for (size_t i = 0; i < toe_.independent.size(); ++i) {
    const int c = toe_.independent[i], j = static_cast<int>(i);
    const int end_q = j < Layout::n_ss ? Layout::q_ss + j : ToeLayout::pitch_end;
    const int end_qs = j < Layout::n_ss ? Layout::qd_ss + j : ToeLayout::dpitch_end;
    P[end_q] = Y.q[c];
    P[end_qs] = heel_im->qd_minus[c] * Ttoe;  // dq/ds with sdot about 1 / Ttoe
    P[ToeLayout::mid + j] = 0.5 * (Sf.q[c] + Y.q[c]);
  }
  // sdot0 only scales the path's s (p'(0) = qd / sdot0; the momentum sigma0 is the flat
  // foot's): about 1 / Ttoe; faster where the walker would not reach s = 1
  P[ToeLayout::sdot0] = 1 / Ttoe;
  for (int k = 0; k < 10; ++k) {
    try {
      evaluate(P, false);
      break;
    } catch (const std::runtime_error&) {
      P[ToeLayout::sdot0] *= 1.3;
    }
  }
  return P;
}

}  // namespace sinew::biped
