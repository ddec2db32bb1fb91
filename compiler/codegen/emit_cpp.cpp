#include "compiler/codegen/emit_cpp.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <tuple>
#include <utility>

#include "compiler/codegen/abi_block.h"
#include "compiler/codegen/codegen.h"
#include "compiler/codegen/hoist.h"
#include "compiler/codegen/sincos4_source.h"
#include "compiler/diagnostics.h"

namespace sinew::codegen {
namespace {

// One line of free text for a // comment: no line breaks, no trailing backslash (it would
// continue the comment onto the next line).
std::string comment_text(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '\n' || c == '\r' ? ' ' : c;
  while (!out.empty() && (out.back() == '\\' || out.back() == ' ')) out.pop_back();
  return out;
}

std::string c_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

// A long text as adjacent literals ("... " "..."), split after spaces, none much longer
// than `width`: the layout (layout.h) breaks lines between them.
std::string c_string_split(const std::string& s, size_t width = 60) {
  std::string out;
  size_t start = 0;
  while (s.size() - start > width) {
    size_t cut = s.rfind(' ', start + width);
    if (cut == std::string::npos || cut <= start) cut = s.find(' ', start + width);
    if (cut == std::string::npos) break;
    out += c_string(s.substr(start, cut + 1 - start)) + " ";
    start = cut + 1;
  }
  return out + c_string(s.substr(start));
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s;
}

std::string shape(const Kernel& k) {
  return "[" + std::to_string(k.rows()) + " x " + std::to_string(k.cols()) + "]";
}

// kernel[row][col] with the row/col names where known; vectors get one index.
std::string entry_label(const Kernel& k, int r, int c) {
  auto name = [](const std::vector<std::string>& names, int i) {
    return names.empty() ? std::to_string(i) : names[i];
  };
  std::string s = k.name;
  if (k.rows() > 1 || (k.rows() == 1 && k.cols() == 1 && !k.row_names.empty()))
    s += "[" + name(k.row_names, r) + "]";
  if (k.cols() > 1 || (k.cols() == 1 && !k.col_names.empty()))
    s += "[" + name(k.col_names, c) + "]";
  return s;
}

std::string signature(const std::string& model, const std::string& fn) {
  return "extern \"C\" void " + model + "_" + fn +
         "(const double* q, const double* qd, const double* p, double* out) noexcept";
}

std::string evaluate_all_signature(const std::string& model) {
  return "extern \"C\" void " + model +
         "_evaluate_all(const double* q, const double* qd, const double* p, "
         "double* const* outs) noexcept";
}

std::string prepare_signature(const std::string& model) {
  return "extern \"C\" void " + model + "_prepare(const double* p, double* pc) noexcept";
}

std::string evaluate_all_prepared_signature(const std::string& model) {
  return "extern \"C\" void " + model +
         "_evaluate_all_prepared(const double* q, const double* qd, const double* p, "
         "const double* pc, double* const* outs) noexcept";
}

std::string ops_summary(const OpCounts& c) {
  std::string s = std::to_string(c.add) + " add, " + std::to_string(c.mul) + " mul, " +
                  std::to_string(c.div) + " div";
  for (const auto& [name, n] : c.calls) s += ", " + std::to_string(n) + " " + name;
  return s;
}

// Prints the straight-line code of one Function; temporaries are numbered in code order.
class Printer {
 public:
  // With h: Part::PerCall leaves the hoisted values out and reads them from pc[];
  // Part::Prepare prints only them.
  enum class Part { All, PerCall, Prepare };
  // batch_trig: sines and cosines of inputs and of sums of inputs go through sincos4
  // (EmitOptions::vector_trig)
  explicit Printer(const Function& f, const Hoisting* h = nullptr, Part part = Part::All,
                   bool batch_trig = false)
      : f_(f), temp_(f.code.size(), -1), h_(h), part_(part), batch_trig_(batch_trig) {
    int n = 0;
    for (size_t i = 0; i < f.code.size(); ++i)
      if (!f.code[i].leaf()) temp_[i] = n++;
  }

  std::string operand(int i) const {
    const Instr& in = f_.code[i];
    if (part_ == Part::PerCall && h_->hoisted[i]) return "pc[" + std::to_string(h_->slot[i]) + "]";
    if (in.op == Op::Const) return format_double(in.value);
    if (in.op == Op::Input) {
      const char* arr = in.input == InputKind::Q ? "q" : in.input == InputKind::Qd ? "qd" : "p";
      return std::string(arr) + "[" + std::to_string(in.index) + "]";
    }
    return "t" + std::to_string(temp_[i]);
  }

  // declarations of code[begin, end); with k, also the stores of its entries (values of
  // f.outputs, row-major), each right after the declaration of its value: an entry kept
  // until the end of the function keeps a register or a stack slot (at n = 7 the mass
  // matrix's 28 distinct entries spilled), one stored at once frees it. Entries whose value
  // is not declared here (leaves, pc[], earlier sections) are stored first.
  void code(std::ostream& s, int begin, int end, const Kernel* k = nullptr,
            const std::vector<int>* entries = nullptr) const {
    std::map<int, std::vector<int>> stored_at;  // value -> its entries
    if (k) {
      for (int e = 0; e < static_cast<int>(entries->size()); ++e) {
        const int v = (*entries)[e];
        if (printed(v) && v >= begin && v < end)
          stored_at[v].push_back(e);
        else
          store(s, *k, *entries, e);
      }
    }
    auto declared = [&](int i) {
      const auto it = stored_at.find(i);
      if (it != stored_at.end())
        for (int e : it->second) store(s, *k, *entries, e);
    };
    // with batch_trig, the sines and cosines of inputs and of sums of inputs in the range
    // (compiler/codegen/angle_sums.h), computed first in one batch of sincos4 calls (their
    // arguments are available from the start; the sums are declared before the batch);
    // each declaration stays where the schedule put it and reads the batch's arrays
    std::vector<int> batch;  // the call of each batched argument (first member of a pair)
    if (batch_trig_ && part_ != Part::Prepare)
      for (int i = begin; i < end; ++i) {
        const Instr& in = f_.code[i];
        if (printed(i) && in.op == Op::Call && (in.fn == Fn::Sin || in.fn == Fn::Cos) &&
            (in.partner < 0 || in.partner > i) && input_sum(in.a))
          batch.push_back(i);
      }
    if (batch.size() < 2) batch.clear();  // one pair: a plain sincos is as fast
    // inputs first and in input order, so that q[0], q[1], ... can load as one vector
    auto key = [&](int i) {
      const Instr& a = f_.code[f_.code[i].a];
      return a.leaf() ? std::tuple(0, static_cast<int>(a.input), a.index)
                      : std::tuple(1, 0, f_.code[i].a);
    };
    std::stable_sort(batch.begin(), batch.end(), [&](int x, int y) { return key(x) < key(y); });
    std::vector<bool> early(f_.code.size(), false);  // sums declared before the batch
    for (int i : batch) mark_sum(f_.code[i].a, begin, early);
    for (int i = begin; i < end; ++i)
      if (early[i]) {
        s << "const double " << operand(i) << " = " << expr(f_.code[i]) << ";\n";
        declared(i);
      }
    const std::string name = "trig" + std::to_string(begin);
    if (!batch.empty()) {
      // The arguments go in as scalars, four per call: an array of them written here and
      // read back as one vector cannot be forwarded from the stores and waits for them
      // (~17 ns for 8 arguments in a microbenchmark, ~2 ns in the chain_7 kernel, where
      // other work overlaps it); the results come back as vectors, which the scalar reads
      // below take without a stall.
      const size_t n = (batch.size() + 3) / 4 * 4;  // whole vectors of 4
      s << "double " << name << "_s[" << n << "], " << name << "_c[" << n << "];\n";
      for (size_t v = 0; v < n; v += 4) {
        s << "sincos4(";
        for (size_t k = v; k < v + 4; ++k)
          s << (k < batch.size() ? operand(f_.code[batch[k]].a) : "0.0") << ", ";
        const std::string at = v ? " + " + std::to_string(v) : std::string();
        s << name << "_s" << at << ", " << name << "_c" << at << ");\n";
      }
      ++batches_;
    }
    auto from_batch = [&](int i, size_t k) {
      return name + (f_.code[i].fn == Fn::Sin ? "_s[" : "_c[") + std::to_string(k) + "]";
    };
    for (int i = begin; i < end; ++i) {
      const Instr& in = f_.code[i];
      if (!printed(i) || early[i]) continue;
      const auto found = std::find(batch.begin(), batch.end(), i);
      const size_t b = static_cast<size_t>(found - batch.begin());
      if (found != batch.end() && in.partner < 0) {
        s << "const double " << operand(i) << " = " << from_batch(i, b) << ";\n";
      } else if (in.partner >= 0) {
        if (in.partner < i) continue;  // printed with its first member
        if (found != batch.end())
          s << "const double " << operand(i) << " = " << from_batch(i, b) << ", "
            << operand(in.partner) << " = " << from_batch(in.partner, b) << ";\n";
        else
          s << "const double " << operand(i) << " = " << expr(in) << ", " << operand(in.partner)
            << " = " << expr(f_.code[in.partner]) << ";\n";
        declared(in.partner);
      } else {
        s << "const double " << operand(i) << " = " << expr(in) << ";\n";
      }
      declared(i);
    }
  }

  // sincos4 batches printed so far (the source needs the helper when any printer made one)
  int batches() const { return batches_; }

 private:
  void store(std::ostream& s, const Kernel& k, const std::vector<int>& entries, int e) const {
    s << "out[" << e << "] = " << operand(entries[e]) << ";  // "
      << comment_text(entry_label(k, e / k.cols(), e % k.cols())) << "\n";
  }

  std::string expr(const Instr& in) const {
    // operands come in Builder order: constants first in products ("2.0 * t3")
    auto bin = [&](const char* op) { return operand(in.a) + " " + op + " " + operand(in.b); };
    switch (in.op) {
      case Op::Add:
        return bin("+");
      case Op::Sub:
        return bin("-");
      case Op::Mul:
        return bin("*");
      case Op::Div:
        return bin("/");
      case Op::Neg:
        return "-" + operand(in.a);
      case Op::Call:
        if (in.fn == Fn::Step) return "(" + operand(in.a) + " > 0.0 ? 1.0 : 0.0)";
        return std::string("std::") + fn_name(in.fn) + "(" + operand(in.a) +
               (in.b >= 0 ? ", " + operand(in.b) : std::string()) + ")";
      case Op::Const:
      case Op::Input:
        break;
    }
    SINEW_ASSERT(false, "Printer::expr: leaf has no expression");
  }

  // code[v] is an input or a sum, difference, negation or integer multiple of such
  bool input_sum(int v) const {
    const Instr& in = f_.code[v];
    switch (in.op) {
      case Op::Input:
        return true;
      case Op::Add:
      case Op::Sub:
        return input_sum(in.a) && input_sum(in.b);
      case Op::Neg:
        return input_sum(in.a);
      case Op::Mul:
        return f_.code[in.a].op == Op::Const && input_sum(in.b);
      default:
        return false;
    }
  }

  // marks the temporaries of the input sum code[v] that code[begin, ...) declares
  void mark_sum(int v, int begin, std::vector<bool>& early) const {
    const Instr& in = f_.code[v];
    if (in.leaf() || v < begin || early[v] || !printed(v)) return;
    early[v] = true;
    mark_sum(in.a, begin, early);
    if (in.b >= 0) mark_sum(in.b, begin, early);
  }

  // code[i] is declared by this printer
  bool printed(int i) const {
    if (f_.code[i].leaf()) return false;
    return part_ == Part::All || h_->hoisted[i] == (part_ == Part::Prepare);
  }

  const Function& f_;
  std::vector<int> temp_;
  const Hoisting* h_;
  Part part_;
  bool batch_trig_;
  mutable int batches_ = 0;
};


// Per kernel of evaluate_all: whether its part of evaluate_all_prepared reads pc, i.e.
// some value its entries depend on is hoisted into prepare.
std::vector<bool> reads_pc(const Function& all, const Hoisting& h) {
  std::vector<bool> out(all.outputs.size(), false);
  for (size_t k = 0; k < all.outputs.size(); ++k) {
    std::vector<bool> seen(all.code.size(), false);
    std::vector<int> todo(all.outputs[k].begin(), all.outputs[k].end());
    while (!todo.empty() && !out[k]) {
      const int v = todo.back();
      todo.pop_back();
      if (v < 0 || seen[v]) continue;
      seen[v] = true;
      const Instr& in = all.code[v];
      if (in.leaf()) continue;
      if (h.hoisted[v]) {
        out[k] = true;
        break;
      }
      todo.push_back(in.a);
      todo.push_back(in.b);
    }
  }
  return out;
}

void unused_inputs(std::ostream& s, const Function& f, bool out_used, const char* out_name) {
  if (!reads(f, InputKind::Q)) s << "(void)q;\n";
  if (!reads(f, InputKind::Qd)) s << "(void)qd;\n";
  if (!reads(f, InputKind::P)) s << "(void)p;\n";
  if (!out_used) s << "(void)" << out_name << ";\n";
}

}  // namespace

std::string emit_header(const KernelSet& ks, const LoweredModel& lm) {
  const std::string& m = ks.model;
  const KernelInputs& in = ks.in;
  std::ostringstream s;
  // lines stay under the 100 columns of clang-format, which would otherwise reflow them
  s << "// " << m << ".h: kernels of model '" << m << "' from " << comment_text(ks.source) << ".\n"
    << "// generated by sinew " << kSinewVersion << " — do not edit.\n"
    << "//\n"
    << "// Calling convention (C ABI; see the SINEW_ABI_V2 block below):\n"
    << "//   void " << m << "_<kernel>(const double* q, const double* qd, const double* p,\n"
    << "//        double* out);\n"
    << "//     q:   " << in.q.size() << " generalized coordinates (below)\n"
    << "//     qd:  " << in.q.size()
    << " velocities; read only by kernels marked 'uses qd', may be null for the others\n"
    << "//     p:   " << in.p.size() << " parameters (below)\n"
    << "//     out: rows*cols doubles, row-major; it must not overlap q, qd or p (entries are\n"
    << "//          stored as soon as they are computed)\n"
    << "//   Kernels do not allocate, throw or touch globals; they are reentrant.\n"
    << "//   " << m << "_evaluate_all(q, qd, p, outs): all kernels at once, sharing\n"
    << "//     subexpressions; outs[k] is the out of kernel k (numbered below) or null to\n"
    << "//     skip it; qd may be null, it then reads as zero velocities.\n"
    << "//   " << m << "_model_info(): the model described (sinew_model_info): sizes, names\n"
    << "//     and units, parameter defaults, cables, motors, contacts, loop rows, actuators,\n"
    << "//     support, the kernel table, the spec hash and the compiler version.\n"
    << "//\n"
    << "// Coordinates q[i] (unit):\n";
  for (size_t i = 0; i < in.q.size(); ++i)
    s << "//   q[" << i << "]  " << comment_text(in.q_names[i])
      << (in.q_units.empty() ? "" : "  (" + comment_text(in.q_units[i]) + ")") << "\n";
  s << "// Parameters p[i] (unit) = default:\n";
  if (in.p.empty()) s << "//   none\n";
  for (size_t i = 0; i < in.p.size(); ++i)
    s << "//   p[" << i << "]  " << comment_text(in.p_names[i])
      << (in.p_units.empty() ? "" : "  (" + comment_text(in.p_units[i]) + ")") << " = "
      << format_double(in.p_defaults[i]) << "\n";
  s << "// Kernels (out is rows x cols, row-major):\n";
  for (size_t k = 0; k < ks.kernels.size(); ++k) {
    const Kernel& kn = ks.kernels[k];
    s << "//   " << k << ": " << kn.name << " " << shape(kn) << (kn.uses_qd ? ", uses qd" : "")
      << "\n"
      << "//        " << comment_text(kn.doc) << "\n";
    if (!kn.row_names.empty()) s << "//        rows: " << comment_text(join(kn.row_names)) << "\n";
    if (!kn.col_names.empty()) s << "//        cols: " << comment_text(join(kn.col_names)) << "\n";
  }
  s << "#pragma once\n\n"
    << "// clang-format off\n"
    << abi_block() << "// clang-format on\n\n"
    << "constexpr int " << m << "_nq = " << in.q.size() << ", " << m << "_np = " << in.p.size()
    << ", " << m << "_npc = " << hoist(lm.all).slots << ";\n\n";
  for (const Kernel& kn : ks.kernels)
    s << "// " << shape(kn) << " " << comment_text(kn.doc) << "\n"
      << signature(m, kn.name) << ";\n";
  s << "// all kernels; outs[k] may be null (skipped)\n"
    << evaluate_all_signature(m) << ";\n"
    << "// evaluate_all in two parts: prepare once per parameter set (pc: " << m << "_npc\n"
    << "// doubles, the values that depend on p alone), then evaluate_all_prepared per call\n"
    << "// (the outs must not overlap pc either)\n"
    << prepare_signature(m) << ";\n"
    << evaluate_all_prepared_signature(m) << ";\n"
    << "extern \"C\" const sinew_model_info* " << m << "_model_info(void);\n";
  return s.str();
}

std::string emit_source(const KernelSet& ks, const LoweredModel& lm,
                        const EmitOptions& options) {
  const std::string& m = ks.model;
  const size_t nk = ks.kernels.size();
  SINEW_ASSERT(lm.kernels.size() == nk && lm.all.outputs.size() == nk,
               "emit_source: lowered model does not match the kernel set");
  const bool vt = options.vector_trig;
  int batches = 0;  // sincos4 batches: the helper goes in front of the code when any
  std::ostringstream s;

  for (size_t k = 0; k < nk; ++k) {
    const Kernel& kn = ks.kernels[k];
    const Function& f = lm.kernels[k];
    Printer pr(f, nullptr, Printer::Part::All, vt);
    s << "// " << kn.name << " " << shape(kn) << ": " << comment_text(kn.doc) << "\n"
      << "// ops: " << ops_summary(count_ops(f)) << "\n"
      << signature(m, kn.name) << " {\n";
    unused_inputs(s, f, kn.rows() * kn.cols() > 0, "out");
    pr.code(s, 0, static_cast<int>(f.code.size()), &kn, &f.outputs[0]);
    s << "}\n\n";
    batches += pr.batches();
  }

  const Function& all = lm.all;
  Printer pr(all, nullptr, Printer::Part::All, vt);
  bool zero_qd = reads(all, InputKind::Qd);
  s << "// all kernels with shared subexpressions; ops: " << ops_summary(count_ops(all)) << "\n";
  if (zero_qd) s << "static const double k_zero_qd[" << ks.in.q.size() << "] = {};  // qd = null\n";
  s << evaluate_all_signature(m) << " {\n";
  unused_inputs(s, all, nk > 0, "outs");
  if (zero_qd) s << "if (!qd) qd = k_zero_qd;\n";
  pr.code(s, 0, all.sections.empty() ? static_cast<int>(all.code.size()) : all.sections[0]);
  for (size_t k = 0; k < nk; ++k) {
    const Kernel& kn = ks.kernels[k];
    s << "if (double* const out = outs[" << k << "]) {  // " << kn.name << " " << shape(kn) << "\n";
    pr.code(s, all.sections[k], all.section_end(static_cast<int>(k)), &kn, &all.outputs[k]);
    s << "}\n";
  }
  s << "}\n\n";
  batches += pr.batches();

  // the same in two parts (hoist.h)
  const Hoisting h = hoist(all);
  {
    Printer pre(all, &h, Printer::Part::Prepare);
    s << "// parameter-only values of evaluate_all; ops: " << ops_summary(count_ops(all, h, true))
      << "\n"
      << prepare_signature(m) << " {\n";
    if (h.slots == 0) s << "(void)p;\n(void)pc;\n";
    pre.code(s, 0, static_cast<int>(all.code.size()));
    for (size_t i = 0; i < all.code.size(); ++i)
      if (h.slot[i] >= 0)
        s << "pc[" << h.slot[i] << "] = " << pre.operand(static_cast<int>(i)) << ";\n";
    s << "}\n\n";
    Printer per(all, &h, Printer::Part::PerCall, vt);
    s << "// evaluate_all after prepare; ops per call: " << ops_summary(count_ops(all, h, false))
      << "\n";
    s << evaluate_all_prepared_signature(m) << " {\n";
    bool reads_p = false;
    for (size_t i = 0; i < all.code.size(); ++i) {
      const Instr& in = all.code[i];
      if (in.leaf() || h.hoisted[i]) continue;
      for (int o : {in.a, in.b})
        if (o >= 0 && all.code[o].op == Op::Input && all.code[o].input == InputKind::P)
          reads_p = true;
    }
    for (const std::vector<int>& out : all.outputs)
      for (int v : out)
        if (all.code[v].op == Op::Input && all.code[v].input == InputKind::P) reads_p = true;
    if (!reads(all, InputKind::Q)) s << "(void)q;\n";
    if (!reads(all, InputKind::Qd)) s << "(void)qd;\n";
    if (!reads_p) s << "(void)p;\n";
    if (h.slots == 0) s << "(void)pc;\n";
    if (nk == 0) s << "(void)outs;\n";
    if (zero_qd) s << "if (!qd) qd = k_zero_qd;\n";
    per.code(s, 0, all.sections.empty() ? static_cast<int>(all.code.size()) : all.sections[0]);
    for (size_t k = 0; k < nk; ++k) {
      const Kernel& kn = ks.kernels[k];
      s << "if (double* const out = outs[" << k << "]) {  // " << kn.name << " " << shape(kn)
        << "\n";
      per.code(s, all.sections[k], all.section_end(static_cast<int>(k)), &kn, &all.outputs[k]);
      s << "}\n";
    }
    s << "}\n\n";
    batches += per.batches();
  }

  // read-only tables of the model (runtime/sinew_abi.h); no zero-sized arrays (ill-formed
  // C++), null instead
  const KernelInputs& in = ks.in;
  const ModelDescription& d = ks.desc;
  // the name of the table, or nullptr when v is empty
  auto names = [&](const std::string& var, const std::vector<std::string>& v) -> std::string {
    if (v.empty()) return "nullptr";
    s << "static const char* const " << var << "[] = {";
    for (size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << c_string(v[i]);
    s << "};\n";
    return var;
  };
  auto ints = [&](const std::string& var, const std::vector<int>& v) -> std::string {
    if (v.empty()) return "nullptr";
    s << "static const int " << var << "[] = {";
    for (size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
    s << "};\n";
    return var;
  };
  // hand-built kernel sets may leave the units out: "" each, so every table has its count
  auto or_blank = [](const std::vector<std::string>& v, size_t n) {
    return v.size() == n ? v : std::vector<std::string>(n);
  };
  const std::string q_names = names("k_q_names", or_blank(in.q_names, in.q.size()));
  const std::string q_units = names("k_q_units", or_blank(in.q_units, in.q.size()));
  const std::string p_names = names("k_p_names", or_blank(in.p_names, in.p.size()));
  const std::string p_units = names("k_p_units", or_blank(in.p_units, in.p.size()));
  std::string p_defaults = "nullptr";
  if (!in.p_defaults.empty()) {
    s << "static const double k_p_defaults[] = {";
    for (size_t i = 0; i < in.p_defaults.size(); ++i)
      s << (i ? ", " : "") << format_double(in.p_defaults[i]);
    s << "};\n";
    p_defaults = "k_p_defaults";
  }
  const std::string cables = names("k_cable_names", d.cable_names);
  const std::string kinds = ints("k_cable_kinds", d.cable_kinds);
  const std::string tension_only = ints("k_cable_tension_only", d.cable_tension_only);
  const std::string cable_params = ints("k_cable_params", d.cable_params);
  const std::string motors = names("k_motor_names", d.motor_names);
  const std::string contacts = names("k_contact_names", d.contact_names);
  const std::string loop_rows = names("k_loop_row_names", d.loop_row_names);
  const std::string actuators = names("k_actuator_names", d.actuator_names);
  std::vector<std::string> rows(nk), cols(nk);
  for (size_t k = 0; k < nk; ++k) {
    rows[k] = names("k_rows_" + std::to_string(k), ks.kernels[k].row_names);
    cols[k] = names("k_cols_" + std::to_string(k), ks.kernels[k].col_names);
  }
  if (nk > 0) {
    const std::vector<bool> pc = reads_pc(all, h);
    s << "static const sinew_kernel_info k_kernels[] = {\n";
    for (size_t k = 0; k < nk; ++k) {
      const Kernel& kn = ks.kernels[k];
      const Function& f = lm.kernels[k];
      std::string flags;
      if (reads(f, InputKind::Qd)) flags += " | SINEW_READS_QD";
      if (reads(f, InputKind::P)) flags += " | SINEW_READS_P";
      if (pc[k]) flags += " | SINEW_READS_PC";
      s << "{" << c_string(kn.name) << ", " << kn.rows() << ", " << kn.cols() << ", " << m << "_"
        << kn.name << ", " << c_string_split(kn.doc) << ", " << c_string(kn.unit) << ", "
        << rows[k] << ", " << cols[k] << ", " << (flags.empty() ? "0" : flags.substr(3))
        << "},\n";
    }
    s << "};\n";
  }
  // one field a line, in the order of sinew_model_info
  s << "static const sinew_model_info k_model_info = {\n"
    << "SINEW_ABI_VERSION,\n"
    << c_string(m) << ",\n"
    << c_string(kSinewVersion) << ",\n"
    << c_string(d.spec_hash) << ",\n"
    << c_string(ks.source) << ",\n"
    << d.dim << ",\n"
    << in.q.size() << ", " << q_names << ", " << q_units << ",\n"
    << in.p.size() << ", " << p_names << ", " << p_units << ", " << p_defaults << ",\n"
    << d.cable_names.size() << ", " << cables << ", " << kinds << ", " << tension_only << ", "
    << cable_params << ",\n"
    << d.motor_names.size() << ", " << motors << ",\n"
    << d.contact_names.size() << ", " << contacts << ",\n"
    << d.loop_row_names.size() << ", " << loop_rows << ",\n"
    << d.actuator_names.size() << ", " << actuators << ",\n"
    << (d.has_support ? 1 : 0) << ", {" << format_double(d.support_x[0]) << ", "
    << format_double(d.support_x[1]) << "},\n"
    << nk << ", " << (nk > 0 ? "k_kernels" : "nullptr") << ",\n"
    << m << "_evaluate_all,\n"
    << h.slots << ", " << m << "_prepare, " << m << "_evaluate_all_prepared,\n"
    << "};\n\n"
    << "extern \"C\" const sinew_model_info* " << m
    << "_model_info(void) { return &k_model_info; }\n";
  std::ostringstream head;
  head << "// " << m << ".cpp: straight-line kernels of model '" << m << "' from "
       << comment_text(ks.source) << ".\n"
       << "// generated by sinew " << kSinewVersion << " — do not edit.\n"
       << "// Each kernel has its own common subexpressions;\n"
       << "// " << m << "_evaluate_all shares them across all kernels.\n"
       << "#include \"" << m << ".h\"\n\n#include <cmath>\n\n";
  if (batches > 0) head << sincos4_source();
  return head.str() + s.str();
}

}  // namespace sinew::codegen
