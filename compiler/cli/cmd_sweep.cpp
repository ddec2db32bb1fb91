// sinew sweep SPEC --vary NAME=FROM:TO:STEPS [--set n=v]... [--cable NAME=LENGTH]...
//   [--guess q] [--stiffness CABLE=K]... [--method auto|arclength|natural] [--json FILE]
//   [--plot FILE.png] [--respect-ranges]
// Continuation of the static equilibrium along a symbolic parameter (NAME) or the held
// length of an inextensible cable (cable:NAME), each point warm-started from the last.
// arclength (trace_equilibrium) follows the branch around limit points and reports limit
// and branch points, holding the set of slack cables found at FROM; natural
// (sweep_equilibrium) solves on the grid and releases slack cables at every point but stops
// at a limit point. auto: arclength when the quantity allows it (a cable length, or a
// parameter of a model with the static_residual_dp kernel). A folded parameter is refused:
// sweeping it would recompile per step, so it must be declared symbolic: true.
// Stability (minimum eigenvalue of the stiffness) at every point when all cables are
// elastic, or every inextensible cable has a --stiffness.
// --respect-ranges: every point is the bounded equilibrium of sinew equilibrium
// --respect-ranges (natural sweep only: the arclength trace has no bounds); each point lists
// the coordinates held on their stops with the reactions, and its stability is on the free
// coordinates.
// Exit status 0 when the sweep reached TO, 3 when it stopped early (what it has is written).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "compiler/cli/analyses.h"
#include "compiler/cli/cli_util.h"
#include "compiler/cli/commands.h"
#include "compiler/program_files.h"
#include "runtime/analysis/continuation.h"
#include "runtime/analysis/joint_ranges.h"
#include "runtime/analysis/result_json.h"

namespace sinew::cli {

namespace {

namespace fs = std::filesystem;

struct Opts {
  std::string spec, json, plot;
  std::vector<std::string> set;
  SweepArgs args;
};
constexpr const char* kVaryHint =
    "for example --vary r_d=0:0.0074:20 (a symbolic parameter) or --vary cable:long=0.17:0.18:10 "
    "(the length of an inextensible cable)";
constexpr const char* kCablePrefix = "cable:";

struct Vary {
  std::string name;  // parameter or cable name
  bool cable = false;
  double from = 0, to = 0;
  int steps = 0;
};

Vary parse_vary(const std::string& text) {
  const std::string element = "--vary " + text;
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw UserError({}, element, "expected NAME=FROM:TO:STEPS", kVaryHint);
  Vary v;
  v.name = text.substr(0, eq);
  if (v.name.rfind(kCablePrefix, 0) == 0) {
    v.cable = true;
    v.name = v.name.substr(std::string(kCablePrefix).size());
  }
  std::vector<std::string> fields;
  size_t start = eq + 1;
  while (true) {
    const size_t colon = text.find(':', start);
    fields.push_back(
        text.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  if (fields.size() != 3)
    throw UserError(
        {}, element,
        "expected NAME=FROM:TO:STEPS, got " + std::to_string(fields.size()) + " field(s) after '='",
        kVaryHint);
  v.from = parse_number(fields[0], element + " FROM");
  v.to = parse_number(fields[1], element + " TO");
  const double steps = parse_number(fields[2], element + " STEPS");
  if (steps < 1 || steps > 100000 || steps != std::floor(steps))
    throw UserError({}, element,
                    "STEPS must be a whole number from 1 to 100000, got '" + fields[2] + "'");
  v.steps = static_cast<int>(steps);
  if (v.from == v.to) throw UserError({}, element, "FROM and TO must differ", kVaryHint);
  return v;
}

std::string symbolic_list(const StaticSession& s) {
  std::string names;
  for (const Parameter& par : s.mech().params)
    if (par.symbolic) names += (names.empty() ? "" : ", ") + par.name;
  return names.empty() ? "(none)" : names;
}

SweepQuantity resolve(const StaticSession& s, const Vary& v, const std::string& text) {
  const std::string element = "--vary " + text;
  try {
    if (v.cable) {
      find_cable(s, v.name, "--vary");
      return SweepQuantity::cable_length(*s.statics, v.name);
    }
    if (s.kernels().find_param(v.name) >= 0) return SweepQuantity::parameter(*s.statics, v.name);
  } catch (const std::invalid_argument& e) {
    throw UserError({}, element, e.what());
  }
  if (s.mech().find_param(v.name) >= 0)
    throw UserError({}, element,
                    "parameter '" + v.name + "' is folded into the kernels (not symbolic)",
                    "declare it 'symbolic: true' in the spec to sweep it (sweep does not "
                    "recompile per step); symbolic parameters: " +
                        symbolic_list(s));
  throw UserError(
      {}, element, "model '" + s.kernels().name() + "' has no parameter '" + v.name + "'",
      "symbolic parameters: " + symbolic_list(s) + "; for a cable length write cable:NAME");
}

// Stability of every converged point from H = equilibrium stiffness + the cable stiffnesses;
// with the ranges as bounds, on the coordinates the stops do not hold.
void add_stability(const StaticSession& s, const std::map<int, double>& stiffness, bool bounded,
                   SweepResult& r) {
  for (SweepPoint& pt : r.points) {
    const EquilibriumResult& e = pt.equilibrium;
    if (!e.converged) continue;
    const Eigen::MatrixXd H =
        equilibrium_stiffness(*s.checked, e.q, e.p) + cable_stiffness(s, stiffness, e.q, e.p);
    pt.stability = bounded ? analyse_stability_on_stops(
                                 H, held_coordinates(s.ranges, e.active_bounds), s.q_names())
                           : analyse_stability(H);
  }
}

nlohmann::json sweep_json(const StaticSession& s, const SweepResult& r, const Vary& v,
                          const std::string& method, bool bounded) {
  nlohmann::json points = nlohmann::json::array();
  for (const SweepPoint& pt : r.points) {
    nlohmann::json j = equilibrium_json(s, pt.equilibrium);
    j["value"] = pt.value;
    if (pt.stability) {
      j["stable"] = pt.stability->stable;
      j["min_eigenvalue"] = std::isfinite(pt.stability->min_eigenvalue)
                                ? nlohmann::json(pt.stability->min_eigenvalue)
                                : nlohmann::json();
    }
    points.push_back(std::move(j));
  }
  nlohmann::json limits = nlohmann::json::array(), branches = nlohmann::json::array();
  for (const auto& e : r.limit_points) limits.push_back(to_json(e));
  for (const auto& e : r.branch_points) branches.push_back(to_json(e));
  return {{"model", s.kernels().name()},
          {"quantity", r.quantity},
          {"varied", (v.cable ? kCablePrefix : "") + v.name},
          {"method", method},
          {"respect_ranges", bounded},
          {"coordinates", s.q_names()},
          {"cables", s.statics->info().cable_names},
          {"stability", !r.points.empty() && r.points.front().stability.has_value()},
          {"points", points},
          {"limit_points", limits},
          {"branch_points", branches},
          {"completed", r.completed},
          {"message", r.message}};
}

void print_table(const StaticSession& s, const SweepResult& r, const std::string& name,
                 bool bounded) {
  const bool stab = !r.points.empty() && r.points.front().stability.has_value();
  std::cout << std::setw(14) << name;
  for (const std::string& n : s.q_names()) std::cout << ' ' << std::setw(14) << n;
  for (const std::string& n : s.statics->info().cable_names)
    std::cout << ' ' << std::setw(14) << ("T_" + n);
  std::cout << ' ' << std::setw(14) << "x_com";
  if (stab)
    std::cout << ' ' << std::setw(14) << "min_eig"
              << " stable";
  std::cout << " valid" << (bounded ? " on_stops" : "") << "\n" << std::setprecision(7);
  for (const SweepPoint& pt : r.points) {
    const EquilibriumResult& e = pt.equilibrium;
    std::cout << std::setw(14) << pt.value;
    for (int i = 0; i < e.q.size(); ++i) std::cout << ' ' << std::setw(14) << e.q[i];
    for (const CableTension& t : e.tensions) std::cout << ' ' << std::setw(14) << t.tension;
    std::cout << ' ' << std::setw(14) << e.com.x();
    if (stab)
      std::cout << ' ' << std::setw(14) << pt.stability->min_eigenvalue << ' ' << std::setw(6)
                << (pt.stability->stable ? "yes" : "no");
    std::cout << ' ' << std::setw(5) << (e.valid ? "yes" : "no");
    if (bounded) {
      std::string held;
      for (const ActiveBound& b : e.active_bounds)
        held += (held.empty() ? "" : ",") + b.coordinate + (b.side == "lower" ? "-" : "+");
      std::cout << ' ' << (held.empty() ? "-" : held);
    }
    std::cout << '\n';
  }
  for (const auto& e : r.limit_points)
    std::cout << "limit point at " << name << " = " << e.lambda << '\n';
  for (const auto& e : r.branch_points)
    std::cout << "branch point at " << name << " = " << e.lambda << '\n';
}

nlohmann::json series(const std::string& label, const std::vector<double>& x,
                      const std::vector<nlohmann::json>& y) {
  return {{"label", label}, {"x", x}, {"y", y}};
}

// The figure description of docs/figures.md: q, tensions and (when known) the minimum
// eigenvalue against the swept value; non-converged points are gaps.
nlohmann::json figure_json(const StaticSession& s, const SweepResult& r) {
  std::vector<double> x;
  const int nq = s.statics->nq(), nc = s.statics->ncables();
  std::vector<std::vector<nlohmann::json>> q(nq), t(nc);
  std::vector<nlohmann::json> eig;
  for (const SweepPoint& pt : r.points) {
    const EquilibriumResult& e = pt.equilibrium;
    x.push_back(pt.value);
    for (int i = 0; i < nq; ++i) q[i].push_back(e.converged ? nlohmann::json(e.q[i]) : nullptr);
    for (int c = 0; c < nc; ++c)
      t[c].push_back(e.converged ? nlohmann::json(e.tensions[c].tension) : nullptr);
    if (pt.stability) eig.push_back(pt.stability->min_eigenvalue);
  }
  nlohmann::json qp = {{"ylabel", "q (rad, m)"}, {"series", nlohmann::json::array()}};
  for (int i = 0; i < nq; ++i) qp["series"].push_back(series(s.q_names()[i], x, q[i]));
  nlohmann::json markers = nlohmann::json::array();
  for (const auto& e : r.limit_points)
    markers.push_back({{"x", e.lambda}, {"y", e.x[0]}, {"label", "limit point"}});
  for (const auto& e : r.branch_points)
    markers.push_back({{"x", e.lambda}, {"y", e.x[0]}, {"label", "branch point"}});
  if (!markers.empty()) qp["markers"] = markers;
  // json::array, not {qp}: a braced list of one json is an array of it for gcc and a copy
  // of it for clang (which implements CWG 2137)
  nlohmann::json panels = nlohmann::json::array({qp});
  if (nc > 0) {
    nlohmann::json tp = {{"ylabel", "tension (N)"}, {"series", nlohmann::json::array()}};
    for (int c = 0; c < nc; ++c)
      tp["series"].push_back(series(s.statics->info().cable_names[c], x, t[c]));
    panels.push_back(tp);
  }
  if (eig.size() == x.size() && !x.empty())
    panels.push_back({{"ylabel", "min eigenvalue of H"},
                      {"series", {series("lambda_min", x, eig)}},
                      {"hlines", {0.0}}});
  return {{"figures",
           {{{"id", "sweep"},
             {"kind", "curves"},
             {"title", s.kernels().name() + ": equilibrium vs " + r.quantity},
             {"xlabel", r.quantity},
             {"panels", panels}}}}};
}

std::string quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Writes the PNG through examples/plot_figures.py in a private temporary directory, then
// copies it to `png`. The script's messages name that directory, so they are only shown
// when it fails.
void plot(const nlohmann::json& figures, const std::string& png) {
  std::string tmpl = (fs::temp_directory_path() / "sinew-sweep-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a temporary directory");
  const fs::path dir = tmpl;
  std::ofstream(dir / "figures.json") << figures.dump(1) << '\n';
  const std::string cmd = "/usr/bin/python3 " +
                          quote(data_file("examples/plot_figures.py")) + " " +
                          quote((dir / "figures.json").string()) + " " + quote(dir.string());
  const int status =
      std::system((cmd + " >" + quote((dir / "log.txt").string()) + " 2>&1").c_str());
  std::error_code ec;
  if (status != 0 || !fs::exists(dir / "sweep.png")) {
    std::ostringstream log;  // (an empty log would set failbit on std::cerr itself)
    log << std::ifstream(dir / "log.txt").rdbuf();
    std::cerr << log.str();
    fs::remove_all(dir, ec);
    throw std::runtime_error("plotting failed (" + cmd + " returned " + std::to_string(status) +
                             "); it needs /usr/bin/python3 with matplotlib (docs/figures.md)");
  }
  fs::copy_file(dir / "sweep.png", png, fs::copy_options::overwrite_existing, ec);
  fs::remove_all(dir);
  if (ec) throw UserError({}, "--plot " + png, "cannot write the figure: " + ec.message());
  std::cerr << "sinew: wrote " << png << '\n';
}

int run(const Opts& o) {
  check_vary(o.args.vary);  // before the spec is opened
  const StaticSession s = open_static_session(o.spec, o.set);
  const SweepRun run = run_sweep(s, o.args, std::cerr);
  if (!run.failure.empty()) {
    std::cerr << run.failure << '\n';
    return kNoResult;
  }
  const SweepResult& r = run.result;
  if (o.json == "-") {
    std::cout << run.doc.dump() << '\n';
  } else {
    if (!o.json.empty()) {
      std::ofstream out(o.json);
      if (!(out << run.doc.dump(1) << '\n'))
        throw UserError({}, "--json " + o.json, "cannot write the file");
      std::cerr << "sinew: wrote " << o.json << '\n';
    }
    print_table(s, r, run.name, run.bounded);
  }
  if (!o.plot.empty()) plot(figure_json(s, r), o.plot);
  return r.completed ? 0 : kNoResult;
}

}  // namespace

void check_vary(const std::string& vary) {
  if (vary.empty()) throw UserError({}, "--vary", "what to vary is required", kVaryHint);
  parse_vary(vary);
}

SweepRun run_sweep(const StaticSession& s, const SweepArgs& a, std::ostream& notes) {
  check_vary(a.vary);
  const Vary v = parse_vary(a.vary);
  SweepRun run;
  run.name = v.name;
  const StaticModel& m = *s.statics;
  const SweepQuantity qty = resolve(s, v, a.vary);
  const std::map<int, double> stiffness = parse_stiffnesses(s, a.stiffness);
  const bool can_trace = qty.kind == SweepQuantity::Kind::CableLength || m.has_residual_dp();
  if (a.method == "arclength" && !can_trace)
    throw UserError({}, "--method arclength",
                    "model '" + m.kernels().name() + "' has no static_residual_dp kernel",
                    "use --method natural");
  const bool bounded = a.respect_ranges && s.ranges.any();
  if (a.respect_ranges && !bounded)
    notes << "sinew: --respect-ranges: no joint of " << m.kernels().name()
          << " has a range; sweeping without bounds\n";
  if (bounded && a.method == "arclength")
    throw UserError({}, "--method arclength --respect-ranges",
                    "the arclength trace cannot hold the joint ranges as bounds",
                    "use --method natural (or auto) with --respect-ranges");
  const bool trace = !bounded && (a.method == "arclength" || (a.method == "auto" && can_trace));
  const std::string method = trace ? "arclength" : "natural";

  EquilibriumInput base;
  base.p = s.p;
  base.target_lengths = held_lengths(s, a.cable, notes,
                                     qty.kind == SweepQuantity::Kind::CableLength ? qty.index : -1);
  const auto& inext = m.inextensible_cables();
  if (qty.kind == SweepQuantity::Kind::Parameter) {
    base.p[qty.index] = v.from;
  } else {
    for (size_t i = 0; i < inext.size(); ++i)
      if (inext[i] == qty.index) base.target_lengths[static_cast<Eigen::Index>(i)] = v.from;
  }
  base.q0 = a.guess.empty() ? s.reference_q : parse_configuration(s, a.guess, "--guess");
  base.F0 = tension_guess(s, base.q0, base.p);

  SweepOptions opt;
  if (bounded) opt.ranges = &s.ranges;
  if (trace) {
    // arclength holds the cable set fixed: start from the equilibrium at FROM with its slack
    // cables released, as solve_equilibrium finds it
    const EquilibriumResult start = solve_equilibrium(m, base);
    if (!start.converged) {
      std::ostringstream why;
      why << "sinew: no equilibrium at " << qty.name << " = " << v.from << ": " << start.message;
      run.failure = why.str();
      return run;
    }
    for (const std::string& w : start.warnings) notes << "sinew: at the start: " << w << '\n';
    base.p = start.p;
    base.q0 = start.q;
    for (size_t i = 0; i < inext.size(); ++i)
      base.F0[static_cast<Eigen::Index>(i)] = start.tensions[inext[i]].tension;
    // STEPS sets the largest arclength step (lambda range = 1), and the first step
    opt.continuation.ds_max = std::min(opt.continuation.ds_max, 1.0 / v.steps);
    opt.continuation.ds = opt.continuation.ds_max;
    opt.continuation.max_points = std::max(opt.continuation.max_points, 50 * v.steps);
  }

  const auto t0 = std::chrono::steady_clock::now();
  auto last = t0;
  const ProgressFn progress = [&](int point, double value) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last >= std::chrono::seconds(1)) {
      notes << "sinew: sweep: point " << point + 1 << ", " << qty.name << " = " << value << '\n';
      last = now;
    }
    return true;
  };
  SweepResult& r = run.result;
  r = trace ? trace_equilibrium(m, base, qty, v.from, v.to, opt, progress)
            : sweep_equilibrium(m, base, qty, v.from, v.to, v.steps, opt, progress);

  bool stability = true;
  for (int c : inext)
    if (!stiffness.count(c)) {
      if (stability)
        notes << "sinew: stability not analysed: inextensible cable '" << m.info().cable_names[c]
              << "' has no stiffness (give --stiffness " << m.info().cable_names[c] << "=K)\n";
      stability = false;
    }
  if (stability) add_stability(s, stiffness, bounded, r);
  // ranges, wrapped angles, full turns and lift-off switches, point by point
  int outside = 0, on_switch = 0, turned = 0;
  for (SweepPoint& pt : r.points) {
    const size_t before = pt.equilibrium.warnings.size();
    review_equilibrium(s, base.q0, pt.equilibrium);
    outside += pt.equilibrium.outside_range.empty() ? 0 : 1;
    for (size_t w = before; w < pt.equilibrium.warnings.size(); ++w) {
      const std::string& text = pt.equilibrium.warnings[w];
      on_switch += text.find("lift-off switch") != std::string::npos;
      turned += text.find("full turn") != std::string::npos;
    }
  }
  if (outside)
    notes << "sinew: warning: " << outside
          << " point(s) lie outside the joint ranges (\"outside_range\" in the JSON)\n";
  if (on_switch)
    notes << "sinew: warning: " << on_switch
          << " point(s) sit on a cable's lift-off switch (see the points' warnings)\n";
  if (turned)
    notes << "sinew: warning: at " << turned
          << " point(s) a coordinate turned more than a full turn from the start\n";

  notes << "sinew: " << method << " sweep of " << qty.name << ": " << r.points.size() << " points, "
        << r.limit_points.size() << " limit point(s), " << r.branch_points.size()
        << " branch point(s); " << r.message << '\n';
  for (const auto& e : r.limit_points)
    notes << "sinew: limit point at " << qty.name << " = " << e.lambda << '\n';
  for (const auto& e : r.branch_points)
    notes << "sinew: branch point at " << qty.name << " = " << e.lambda << '\n';
  int invalid = 0;
  for (const SweepPoint& pt : r.points) invalid += pt.equilibrium.valid ? 0 : 1;
  bool slackable = false;  // a cable the natural sweep could release
  for (int c = 0; c < m.ncables(); ++c)
    slackable = slackable || (!m.info().inextensible[c] && m.info().tension_only[c]);
  if (invalid)
    notes << "sinew: warning: " << invalid << " point(s) are not valid equilibria (see "
          << "\"valid\" and \"message\" per point)"
          << (trace && slackable ? "; --method natural releases slack cables at every point" : "")
          << '\n';

  run.bounded = bounded;
  run.doc = sweep_json(s, r, v, method, bounded);
  return run;
}

Command add_sweep(CLI::App& app) {
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("sweep", "continuation of the equilibrium along a parameter");
  sub->add_option("spec", o->spec, "spec file (YAML)")->required();
  sub->add_option("--vary", o->args.vary,
                  "NAME=FROM:TO:STEPS (symbolic parameter) or cable:NAME=FROM:TO:STEPS (held "
                  "length of an inextensible cable, m)");
  sub->add_option("--set", o->set, "name=value for a parameter (repeatable)");
  sub->add_option("--cable", o->args.cable,
                  "NAME=LENGTH: hold inextensible cable NAME at LENGTH m (default: its length "
                  "at reference_q)");
  sub->add_option("--guess", o->args.guess, "initial configuration at FROM (default: reference_q)");
  sub->add_option("--stiffness", o->args.stiffness,
                  "CABLE=K: stiffness of an inextensible cable for the stability (N/m)");
  sub->add_option("--method", o->args.method, "auto (default), arclength or natural")
      ->check(CLI::IsMember({"auto", "arclength", "natural"}));
  sub->add_option("--json", o->json, "write the sweep as JSON to FILE ('-': stdout, no table)");
  sub->add_option("--plot", o->plot, "write a figure of q, tensions, min eigenvalue to FILE.png");
  sub->add_flag("--respect-ranges", o->args.respect_ranges,
                "solve every point with the joints' ranges as bounds (natural sweep) and list "
                "the coordinates held on their stops");
  return {sub, [o] { return run(*o); }};
}

}  // namespace sinew::cli
