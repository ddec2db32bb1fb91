// bench/compare/harness.cpp: times one planar n-link chain (or one spec) in Sinew, SymPy and
// MuJoCo and checks that they agree. Built and run by bench/compare/run; prints one JSON object.
//
//   harness --n N [--p P1,P2,...] [--sinew LIB.so MODEL] [--sympy LIB.so] [--mujoco CHAIN.xml]
//           [--target-ms MS] [--batches B]
//
// Sinew: LIB.so is the generated MODEL.cpp compiled as the JIT does (c++ -O2 -std=c++17
// -shared -fPIC ...); the kernels are found through MODEL_model_info(). SymPy: LIB.so holds
// `void sympy_chain_MG(const double* q, const double* p, double* M, double* G)` (M full n x n
// row-major, G n), compiled with the same flags. Both are loaded with dlopen, so every call is
// an opaque call into a shared object, as for a JIT-loaded Sinew model.
//
// Timing: K = 64 random input sets (q uniform in [-pi, pi], qd in [-2, 2]) are cycled
// through, so no call can be hoisted or answered from the previous one; the outputs go to
// memory behind an asm barrier. Each measurement gets R calls per batch, R calibrated so that
// a batch takes about --target-ms (default 2 ms) of CPU. The measurements are interleaved: B
// rounds (default 31), each running one batch of every measurement, so all of them see the
// same load on a shared machine. Result: the median over rounds of the batch's thread CPU
// time (CLOCK_THREAD_CPUTIME_ID) / R, ns per call: on an idle machine the same as wall time,
// on a loaded one it leaves out the time the thread was descheduled. "min": the fastest
// batch (CPU); "wall": the median of the wall-clock batch times.
//
// Parameters: --p (m1, l1, c1, I1, m2, ...: make_chains.defaults), the order of the Sinew
// model's p (checked against its p_defaults) and of the SymPy code; the MJCF (mjcf.py) carries
// the same numbers. Without --p, the Sinew model's p_defaults.
//
// Checks: M, G and h of each peer against Sinew at the 64 states (max |difference| / max
// |entry| per state, the largest over states); without Sinew, MuJoCo's M against SymPy's.
#include <dlfcn.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "../../runtime/sinew_abi.h"

namespace {

constexpr int K = 64;
using Clock = std::chrono::steady_clock;

inline void clobber(void* p) { asm volatile("" : : "g"(p) : "memory"); }

double thread_cpu_ns() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e9 * static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec);
}

struct Sample {
  double wall, cpu;  // ns
};

struct Measurement {
  std::string name;
  std::function<Sample(long)> batch;  // runs r calls, returns the elapsed wall and CPU ns
  long r = 1;
  std::vector<double> per, per_cpu;  // ns per call, one per round
  double median = 0, min = 0, median_wall = 0;
};

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

class Bench {
 public:
  Bench(int rounds, double target_ns) : rounds_(rounds), target_ns_(target_ns) {}

  template <class F>
  void add(const std::string& name, F f) {
    Measurement m;
    m.name = name;
    m.batch = [f](long r) mutable {
      const double c0 = thread_cpu_ns();
      const auto t0 = Clock::now();
      for (long i = 0; i < r; ++i) f(i);
      const double wall = std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
      return Sample{wall, thread_cpu_ns() - c0};
    };
    // calibrate: double r until a batch takes a quarter of the target, then scale (the fastest
    // of three tries, so that a busy machine does not shrink the batches)
    for (;;) {
      const double ns = std::min({m.batch(m.r).cpu, m.batch(m.r).cpu, m.batch(m.r).cpu});
      if (ns > target_ns_ / 4 || m.r > (1L << 26)) {
        m.r = std::max<long>(1, static_cast<long>(static_cast<double>(m.r) * target_ns_ /
                                                  std::max(ns, 1.0)));
        break;
      }
      m.r *= 2;
    }
    ms_.push_back(std::move(m));
  }

  void run() {
    for (auto& m : ms_) m.batch(m.r);  // warm up
    for (int b = 0; b < rounds_; ++b)
      for (auto& m : ms_) {
        const Sample t = m.batch(m.r);
        m.per.push_back(t.wall / static_cast<double>(m.r));
        m.per_cpu.push_back(t.cpu / static_cast<double>(m.r));
      }
    for (auto& m : ms_) {
      m.median = median_of(m.per_cpu);
      m.min = *std::min_element(m.per_cpu.begin(), m.per_cpu.end());
      m.median_wall = median_of(m.per);
    }
  }

  double median(const std::string& name) const { return find(name).median; }
  double min(const std::string& name) const { return find(name).min; }
  const std::vector<Measurement>& all() const { return ms_; }

 private:
  const Measurement& find(const std::string& name) const {
    for (const auto& m : ms_)
      if (m.name == name) return m;
    std::fprintf(stderr, "harness: no measurement %s\n", name.c_str());
    std::exit(2);
  }
  int rounds_;
  double target_ns_;
  std::vector<Measurement> ms_;
};

void* open_lib(const std::string& path) {
  void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    std::fprintf(stderr, "harness: dlopen %s: %s\n", path.c_str(), dlerror());
    std::exit(2);
  }
  return h;
}

double max_rel_diff(const double* a, const double* b, size_t len) {
  double scale = 0, d = 0;
  for (size_t i = 0; i < len; ++i) scale = std::max(scale, std::fabs(a[i]));
  for (size_t i = 0; i < len; ++i) d = std::max(d, std::fabs(a[i] - b[i]));
  return scale > 0 ? d / scale : d;
}

std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  int n = 0, rounds = 31;
  double target_ns = 2e6;
  std::string sinew_lib, sinew_model, sympy_lib, mjcf;
  std::vector<double> p;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&] {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "harness: %s needs a value\n", a.c_str());
        std::exit(1);
      }
      return std::string(argv[++i]);
    };
    if (a == "--n") {
      n = std::atoi(next().c_str());
    } else if (a == "--p") {
      const std::string v = next();
      for (size_t pos = 0; pos <= v.size();) {
        size_t e = v.find(',', pos);
        if (e == std::string::npos) e = v.size();
        p.push_back(std::atof(v.substr(pos, e - pos).c_str()));
        pos = e + 1;
      }
    } else if (a == "--sinew") {
      sinew_lib = next();
      sinew_model = next();
    } else if (a == "--sympy") {
      sympy_lib = next();
    } else if (a == "--mujoco") {
      mjcf = next();
    } else if (a == "--target-ms") {
      target_ns = 1e6 * std::atof(next().c_str());
    } else if (a == "--batches") {
      rounds = std::max(1, std::atoi(next().c_str()));
    } else {
      std::fprintf(stderr, "harness: unknown argument %s\n", a.c_str());
      return 1;
    }
  }
  if (n <= 0 || (sinew_lib.empty() && p.empty())) {
    std::fprintf(stderr, "harness: --n N, and --p or --sinew, are required\n");
    return 1;
  }
  const size_t un = static_cast<size_t>(n);

  // ---- Sinew model
  const sinew_model_info* info = nullptr;
  sinew_kernel_fn kM = nullptr, kG = nullptr, kH = nullptr;
  int iM = -1, iG = -1, iH = -1;
  // evaluate_all split by hoisting (compiler/codegen/hoist.h); absent in older output
  using prepare_fn = void (*)(const double*, double*);
  using prepared_fn = void (*)(const double*, const double*, const double*, const double*,
                               double* const*);
  prepare_fn prepare = nullptr;
  prepared_fn prepared = nullptr;
  if (!sinew_lib.empty()) {
    void* hs = open_lib(sinew_lib);
    prepare = reinterpret_cast<prepare_fn>(dlsym(hs, (sinew_model + "_prepare").c_str()));
    prepared = reinterpret_cast<prepared_fn>(
        dlsym(hs, (sinew_model + "_evaluate_all_prepared").c_str()));
    using info_fn = const sinew_model_info* (*)();
    auto info_f = reinterpret_cast<info_fn>(dlsym(hs, (sinew_model + "_model_info").c_str()));
    if (!info_f) {
      std::fprintf(stderr, "harness: %s_model_info not found\n", sinew_model.c_str());
      return 2;
    }
    info = info_f();
    if (p.empty()) p.assign(info->p_defaults, info->p_defaults + info->np);
    if (info->nq != n || static_cast<size_t>(info->np) != p.size()) {
      std::fprintf(stderr, "harness: model has nq = %d, np = %d, expected %d, %zu\n", info->nq,
                   info->np, n, p.size());
      return 2;
    }
    for (size_t i = 0; i < p.size(); ++i)
      if (std::fabs(info->p_defaults[i] - p[i]) > 1e-12 * std::fabs(p[i])) {
        std::fprintf(stderr, "harness: p[%zu] = %g but the model's default is %g\n", i, p[i],
                     info->p_defaults[i]);
        return 2;
      }
    if (info->nkernels > 64) {
      std::fprintf(stderr, "harness: more than 64 kernels\n");
      return 2;
    }
    auto kernel = [&](const char* name, int& index) -> sinew_kernel_fn {
      for (int k = 0; k < info->nkernels; ++k)
        if (std::strcmp(info->kernels[k].name, name) == 0) {
          index = k;
          return info->kernels[k].fn;
        }
      std::fprintf(stderr, "harness: kernel %s not in model %s (compile with --dynamics on)\n",
                   name, info->name);
      std::exit(2);
    };
    kM = kernel("mass_matrix", iM);
    kG = kernel("gravity", iG);
    kH = kernel("bias", iH);
  }

  // ---- inputs
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> uq(-M_PI, M_PI), uqd(-2.0, 2.0);
  std::vector<double> Q(K * un), QD(K * un);
  for (auto& x : Q) x = uq(rng);
  for (auto& x : QD) x = uqd(rng);
  const double* Qp = Q.data();
  const double* QDp = QD.data();
  auto qk = [Qp, un](long i) { return Qp + static_cast<size_t>(i & (K - 1)) * un; };
  auto qdk = [QDp, un](long i) { return QDp + static_cast<size_t>(i & (K - 1)) * un; };
  const double* pp = p.data();

  std::vector<double> Mv(un * un), Gv(un), Hv(un);
  double* M = Mv.data();
  double* G = Gv.data();
  double* H = Hv.data();
  Bench bench(rounds, target_ns);

  // ---- Sinew
  double* outs_mg[64] = {nullptr};
  double* outs_mh[64] = {nullptr};
  if (info) {
    outs_mg[iM] = M, outs_mg[iG] = G;
    outs_mh[iM] = M, outs_mh[iH] = H;
    bench.add("sinew M", [=](long i) { kM(qk(i), nullptr, pp, M), clobber(M); });
    bench.add("sinew G", [=](long i) { kG(qk(i), nullptr, pp, G), clobber(G); });
    bench.add("sinew h", [=](long i) { kH(qk(i), qdk(i), pp, H), clobber(H); });
    bench.add("sinew M+G", [=](long i) {
      kM(qk(i), nullptr, pp, M);
      kG(qk(i), nullptr, pp, G);
      clobber(M), clobber(G);
    });
    bench.add("sinew M+h", [=](long i) {
      kM(qk(i), nullptr, pp, M);
      kH(qk(i), qdk(i), pp, H);
      clobber(M), clobber(H);
    });
    auto ev = info->evaluate_all;
    bench.add("sinew evaluate_all(M,G)", [=, &outs_mg](long i) {
      ev(qk(i), nullptr, pp, outs_mg);
      clobber(M), clobber(G);
    });
    bench.add("sinew evaluate_all(M,h)", [=, &outs_mh](long i) {
      ev(qk(i), qdk(i), pp, outs_mh);
      clobber(M), clobber(H);
    });
    if (prepare && prepared) {
      static std::vector<double> pc(1 << 16);  // prepare once: the parameters do not change
      prepare(pp, pc.data());
      const double* pcp = pc.data();
      bench.add("sinew prepared(M,G)", [=, &outs_mg](long i) {
        prepared(qk(i), nullptr, pp, pcp, outs_mg);
        clobber(M), clobber(G);
      });
      bench.add("sinew prepared(M,h)", [=, &outs_mh](long i) {
        prepared(qk(i), qdk(i), pp, pcp, outs_mh);
        clobber(M), clobber(H);
      });
    }
  }

  // ---- SymPy
  using mg_fn = void (*)(const double*, const double*, double*, double*);
  mg_fn sympy_mg = nullptr;
  if (!sympy_lib.empty()) {
    void* hp = open_lib(sympy_lib);
    sympy_mg = reinterpret_cast<mg_fn>(dlsym(hp, "sympy_chain_MG"));
    if (!sympy_mg) {
      std::fprintf(stderr, "harness: sympy_chain_MG not found in %s\n", sympy_lib.c_str());
      return 2;
    }
    bench.add("sympy M+G", [=](long i) { sympy_mg(qk(i), pp, M, G), clobber(M), clobber(G); });
  }

  // ---- MuJoCo
  mjModel* m = nullptr;
  mjData* d = nullptr;
  if (!mjcf.empty()) {
    char err[1000] = "";
    m = mj_loadXML(mjcf.c_str(), nullptr, err, sizeof err);
    if (!m) {
      std::fprintf(stderr, "harness: mj_loadXML %s: %s\n", mjcf.c_str(), err);
      return 2;
    }
    if (m->nv != n) {
      std::fprintf(stderr, "harness: MJCF has nv = %d, expected %d\n", m->nv, n);
      return 2;
    }
    d = mj_makeData(m);
    const size_t bytes = un * sizeof(double);
    // M: mj_fwdPosition (kinematics, com, composite rigid body, factorisation, ...) + mj_fullM
    bench.add("mujoco M", [=](long i) {
      std::memcpy(d->qpos, qk(i), bytes);
      mj_fwdPosition(m, d);
      mj_fullM(m, M, d->qM);
      clobber(M);
    });
    // bias: mj_fwdVelocity (com velocities, passive forces, RNE -> qfrc_bias), varying qvel;
    // its position-dependent inputs come from the last mj_fwdPosition of the previous entry
    // (the same kind of state, a different random q each batch).
    bench.add("mujoco h", [=](long i) {
      std::memcpy(d->qvel, qdk(i), bytes);
      mj_fwdVelocity(m, d);
      clobber(d->qfrc_bias);
    });
    // the least MuJoCo needs for M: kinematics + com + crb + fullM (no collision, no
    // factorisation, no tendons/transmission)
    bench.add("mujoco M_min", [=](long i) {
      std::memcpy(d->qpos, qk(i), bytes);
      mj_kinematics(m, d);
      mj_comPos(m, d);
      mj_crb(m, d);
      mj_fullM(m, M, d->qM);
      clobber(M);
    });
  }

  bench.run();

  // ---- checks (after timing; reference: Sinew, else SymPy's M)
  double eSyM = 0, eSyG = 0, eMjM = 0, eMjH = 0;
  std::vector<double> rM(un * un), rG(un), rH(un);
  for (long i = 0; i < K; ++i) {
    if (info) {
      kM(qk(i), nullptr, pp, rM.data());
      kG(qk(i), nullptr, pp, rG.data());
      kH(qk(i), qdk(i), pp, rH.data());
    }
    if (sympy_mg) {
      sympy_mg(qk(i), pp, M, G);
      if (info) {
        eSyM = std::max(eSyM, max_rel_diff(rM.data(), M, un * un));
        eSyG = std::max(eSyG, max_rel_diff(rG.data(), G, un));
      } else {
        std::copy(M, M + un * un, rM.begin());
      }
    }
    if (m) {
      std::memcpy(d->qpos, qk(i), un * sizeof(double));
      std::memcpy(d->qvel, qdk(i), un * sizeof(double));
      mj_fwdPosition(m, d);
      mj_fwdVelocity(m, d);
      mj_fullM(m, M, d->qM);
      if (info || sympy_mg) eMjM = std::max(eMjM, max_rel_diff(rM.data(), M, un * un));
      if (info) eMjH = std::max(eMjH, max_rel_diff(rH.data(), d->qfrc_bias, un));
    }
  }

  // ---- output
  std::string out = "{\"n\": " + std::to_string(n);
  if (info) {
    out += ", \"sinew\": {";
    bool first = true;
    for (const auto& ms : bench.all())
      if (ms.name.rfind("sinew ", 0) == 0) {
        out += (first ? "\"" : ", \"") + ms.name.substr(6) + "\": " + num(ms.median);
        first = false;
      }
    out += "}";
  }
  if (sympy_mg) {
    out += ", \"sympy\": {\"M+G\": " + num(bench.median("sympy M+G"));
    if (info) out += ", \"check_M_rel\": " + num(eSyM) + ", \"check_G_rel\": " + num(eSyG);
    out += "}";
  }
  if (m) {
    const double tM = bench.median("mujoco M"), th = bench.median("mujoco h");
    out += ", \"mujoco\": {\"M\": " + num(tM) + ", \"h\": " + num(th) +
           ", \"M+h\": " + num(tM + th) + ", \"M_min\": " + num(bench.median("mujoco M_min")) +
           ", \"version\": \"" + mj_versionString() + "\"";
    if (info || sympy_mg)
      out += std::string(", \"check_M_rel\": ") + num(eMjM) + ", \"check_M_against\": \"" +
             (info ? "sinew" : "sympy") + "\"";
    if (info) out += ", \"check_h_rel\": " + num(eMjH);
    out += "}";
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  out += ", \"min\": {";
  bool first = true;
  for (const auto& ms : bench.all()) {
    out += (first ? "\"" : ", \"") + ms.name + "\": " + num(ms.min);
    first = false;
  }
  out += "}, \"wall\": {";
  first = true;
  for (const auto& ms : bench.all()) {
    out += (first ? "\"" : ", \"") + ms.name + "\": " + num(ms.median_wall);
    first = false;
  }
  out += "}, \"calls_per_batch\": {";
  first = true;
  for (const auto& ms : bench.all()) {
    out += (first ? "\"" : ", \"") + ms.name + "\": " + std::to_string(ms.r);
    first = false;
  }
  out += "}, \"rounds\": " + std::to_string(rounds) + "}";
  std::printf("%s\n", out.c_str());
  return 0;
}
