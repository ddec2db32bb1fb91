// libclang walk of one translation unit: the rules and the operation count of
// embedded_check.h. Only cursors spelled in the main file are judged; headers give types.
#include "tools/embedded_check/embedded_check.h"

#include <clang-c/Index.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace sinew::embedded {

namespace {

std::string str(CXString s) {
  const char* c = clang_getCString(s);
  std::string out = c ? c : "";
  clang_disposeString(s);
  return out;
}

std::vector<CXCursor> children(CXCursor c) {
  std::vector<CXCursor> out;
  clang_visitChildren(
      c,
      [](CXCursor child, CXCursor, CXClientData data) {
        static_cast<std::vector<CXCursor>*>(data)->push_back(child);
        return CXChildVisit_Continue;
      },
      &out);
  return out;
}

bool is_floating(CXType t) {
  const CXTypeKind k = clang_getCanonicalType(t).kind;
  return k == CXType_Double || k == CXType_Float || k == CXType_LongDouble;
}

// const all the way down through arrays: `static const char* const names[]` is, `static
// double table[3]` and `static const char* names[]` (the pointers can be reassigned) are not
bool deeply_const(CXType t) {
  // a qualifier on an array is one on its elements (libclang may report it on either level)
  for (t = clang_getCanonicalType(t);; t = clang_getCanonicalType(clang_getArrayElementType(t))) {
    if (clang_isConstQualifiedType(t)) return true;
    if (t.kind != CXType_ConstantArray && t.kind != CXType_IncompleteArray &&
        t.kind != CXType_VariableArray && t.kind != CXType_DependentSizedArray)
      return false;
  }
}

// <cmath>: the functions a kernel may call besides those defined in its own file.
const std::set<std::string>& cmath_names() {
  static const std::set<std::string> names = {
      "sin",   "cos",  "tan",      "asin",  "acos",      "atan",     "atan2", "sinh",
      "cosh",  "tanh", "asinh",    "acosh", "atanh",     "exp",      "exp2",  "expm1",
      "log",   "log2", "log10",    "log1p", "pow",       "sqrt",     "cbrt",  "hypot",
      "fabs",  "abs",  "fmin",     "fmax",  "fma",       "floor",    "ceil",  "round",
      "trunc", "fmod", "copysign", "rint",  "nearbyint", "remainder"};
  return names;
}
const std::set<std::string>& heap_functions() {
  static const std::set<std::string> names = {"malloc", "calloc",        "realloc",
                                              "free",   "aligned_alloc", "posix_memalign",
                                              "strdup", "make_unique",   "make_shared"};
  return names;
}
// std templates and typedefs that own heap memory
const std::set<std::string>& heap_types() {
  static const std::set<std::string> names = {"vector",
                                              "deque",
                                              "list",
                                              "forward_list",
                                              "map",
                                              "multimap",
                                              "set",
                                              "multiset",
                                              "unordered_map",
                                              "unordered_set",
                                              "unordered_multimap",
                                              "unordered_multiset",
                                              "basic_string",
                                              "string",
                                              "wstring",
                                              "u16string",
                                              "u32string",
                                              "stack",
                                              "queue",
                                              "priority_queue",
                                              "unique_ptr",
                                              "shared_ptr",
                                              "weak_ptr",
                                              "function",
                                              "any",
                                              "valarray",
                                              "allocator"};
  return names;
}

bool in_std(CXCursor c) {
  for (CXCursor p = clang_getCursorSemanticParent(c);
       !clang_Cursor_isNull(p) && p.kind != CXCursor_TranslationUnit;
       p = clang_getCursorSemanticParent(p))
    if (p.kind == CXCursor_Namespace && str(clang_getCursorSpelling(p)) == "std") return true;
  return false;
}

struct Token {
  unsigned offset;
  std::string spelling;
};

class Walker {
 public:
  Walker(CXTranslationUnit tu, FileReport& report) : tu_(tu), report_(report) {
    file_ = clang_getFile(tu_, report_.file.c_str());
    size_t size = 0;
    clang_getFileContents(tu_, file_, &size);
    const CXSourceRange all =
        clang_getRange(clang_getLocationForOffset(tu_, file_, 0),
                       clang_getLocationForOffset(tu_, file_, static_cast<unsigned>(size)));
    CXToken* tokens = nullptr;
    unsigned n = 0;
    clang_tokenize(tu_, all, &tokens, &n);
    tokens_.reserve(n);
    for (unsigned i = 0; i < n; ++i) {
      unsigned off = 0;
      clang_getSpellingLocation(clang_getTokenLocation(tu_, tokens[i]), nullptr, nullptr, nullptr,
                                &off);
      tokens_.push_back({off, str(clang_getTokenSpelling(tu_, tokens[i]))});
    }
    clang_disposeTokens(tu_, tokens, n);
  }

  void run() {
    walk(clang_getTranslationUnitCursor(tu_));
    find_recursion();
    for (auto& [usr, fn] : functions_) {
      FlopCount& count = report_.functions[fn.name];
      count = fn.count;
      // a sin and a cos of the same argument: one sincos (the compiler's pairs)
      for (auto& [arg, sc] : fn.trig) {
        const int pairs = std::min(sc.first, sc.second);
        if (pairs) count.calls["sincos"] += pairs;
        if (sc.first - pairs) count.calls["sin"] += sc.first - pairs;
        if (sc.second - pairs) count.calls["cos"] += sc.second - pairs;
      }
    }
  }

 private:
  struct Function {
    std::string name;
    FlopCount count;
    std::map<std::string, std::pair<int, int>> trig;  // argument text -> (sin, cos) calls
  };
  struct Call {
    std::string caller, callee;  // USRs
    CXCursor at;
  };

  bool in_main(CXCursor c) const {
    return clang_Location_isFromMainFile(clang_getCursorLocation(c)) != 0;
  }
  unsigned offset(CXSourceLocation l) const {
    unsigned off = 0;
    clang_getSpellingLocation(l, nullptr, nullptr, nullptr, &off);
    return off;
  }
  // the first token at or after a source offset
  const Token* token_at(unsigned off) const {
    auto it = std::lower_bound(tokens_.begin(), tokens_.end(), off,
                               [](const Token& t, unsigned o) { return t.offset < o; });
    return it == tokens_.end() ? nullptr : &*it;
  }
  std::string text(CXCursor c) const {
    const CXSourceRange r = clang_getCursorExtent(c);
    const unsigned b = offset(clang_getRangeStart(r)), e = offset(clang_getRangeEnd(r));
    std::string s;
    for (const Token* t = token_at(b); t && t != tokens_.data() + tokens_.size() && t->offset < e;
         ++t)
      s += t->spelling + " ";
    return s;
  }
  // the operator of a binary operator: the first token after its left operand
  std::string binary_op(CXCursor c) const {
    const std::vector<CXCursor> kids = children(c);
    if (kids.empty()) return "";
    const Token* t = token_at(offset(clang_getRangeEnd(clang_getCursorExtent(kids[0]))));
    return t ? t->spelling : "";
  }
  // the operator of a unary operator: its first token, or its last for i++ and i--
  std::string unary_op(CXCursor c, bool* postfix = nullptr) const {
    const CXSourceRange r = clang_getCursorExtent(c);
    const Token* t = token_at(offset(clang_getRangeStart(r)));
    static const std::set<std::string> prefix = {"-", "+", "++", "--", "!", "~", "*", "&"};
    if (t && prefix.count(t->spelling)) {
      if (postfix) *postfix = false;
      return t->spelling;
    }
    const unsigned e = offset(clang_getRangeEnd(r));
    auto it = std::lower_bound(tokens_.begin(), tokens_.end(), e,
                               [](const Token& tk, unsigned o) { return tk.offset < o; });
    if (postfix) *postfix = true;
    return it == tokens_.begin() ? "" : std::prev(it)->spelling;
  }

  void violation(CXCursor c, const std::string& rule, const std::string& message) {
    CXFile f;
    unsigned line = 0, col = 0;
    clang_getSpellingLocation(clang_getCursorLocation(c), &f, &line, &col, nullptr);
    report_.violations.push_back({report_.file, line, col, rule, message});
  }

  std::string usr(CXCursor c) const { return str(clang_getCursorUSR(clang_getCanonicalCursor(c))); }

  void walk(CXCursor c) {
    const bool main = in_main(c);
    bool entered = false;
    if (main) entered = judge(c);
    if (main || c.kind == CXCursor_TranslationUnit || c.kind == CXCursor_Namespace ||
        c.kind == CXCursor_LinkageSpec)
      for (CXCursor k : children(c)) walk(k);
    if (entered) current_.pop_back();
  }

  Function* current() { return current_.empty() ? nullptr : &functions_[current_.back()]; }

  // Judges one cursor of the main file; true when it opens a function body.
  bool judge(CXCursor c) {
    switch (c.kind) {
      case CXCursor_FunctionDecl:
      case CXCursor_CXXMethod:
      case CXCursor_Constructor:
      case CXCursor_Destructor:
      case CXCursor_ConversionFunction:
      case CXCursor_FunctionTemplate:
        if (!clang_isCursorDefinition(c)) return false;
        current_.push_back(usr(c));
        functions_[current_.back()].name = str(clang_getCursorSpelling(c));
        return true;
      case CXCursor_CXXNewExpr:
        violation(c, "heap", "new expression: kernels do not allocate");
        break;
      case CXCursor_CXXDeleteExpr:
        violation(c, "heap", "delete expression: kernels do not allocate");
        break;
      case CXCursor_CXXThrowExpr:
        violation(c, "exceptions", "throw: kernels do not throw");
        break;
      case CXCursor_CXXTryStmt:
        violation(c, "exceptions", "try block: kernels do not use exceptions");
        break;
      case CXCursor_WhileStmt:
        violation(c, "loop", "while loop: no constant bound");
        break;
      case CXCursor_DoStmt:
        violation(c, "loop", "do loop: no constant bound");
        break;
      case CXCursor_GotoStmt:
      case CXCursor_IndirectGotoStmt:
        violation(c, "loop", "goto: control flow without a constant bound");
        break;
      case CXCursor_CXXForRangeStmt:
        violation(c, "loop", "range-for loop: write a for loop with a constant bound");
        break;
      case CXCursor_ForStmt:
        check_for(c);
        break;
      case CXCursor_TemplateRef:
      case CXCursor_TypeRef: {
        const CXCursor d = clang_getCursorReferenced(c);
        const std::string name = str(clang_getCursorSpelling(d));
        if (heap_types().count(name) && in_std(d))
          violation(c, "heap", "std::" + name + ": a container that allocates");
        break;
      }
      case CXCursor_VarDecl:
        check_variable(c);
        break;
      case CXCursor_CallExpr:
        check_call(c);
        break;
      case CXCursor_BinaryOperator:
      case CXCursor_CompoundAssignOperator:
        if (Function* f = current(); f && is_floating(clang_getCursorType(c))) {
          std::string op = binary_op(c);
          if (c.kind == CXCursor_CompoundAssignOperator && !op.empty()) op.pop_back();
          if (op == "+" || op == "-") ++f->count.add;
          if (op == "*") ++f->count.mul;
          if (op == "/") ++f->count.div;
        }
        break;
      case CXCursor_UnaryOperator:
        if (Function* f = current(); f && is_floating(clang_getCursorType(c))) {
          const std::vector<CXCursor> kids = children(c);
          const bool literal = !kids.empty() && (kids[0].kind == CXCursor_FloatingLiteral ||
                                                 kids[0].kind == CXCursor_IntegerLiteral);
          if (unary_op(c) == "-" && !literal) ++f->count.add;  // negation, as Op::Neg
        }
        break;
      case CXCursor_ConditionalOperator:
        // the step function, printed (x > 0.0 ? 1.0 : 0.0)
        if (Function* f = current(); f && is_floating(clang_getCursorType(c))) {
          const std::string t = text(c);
          if (t.find("> 0.0 ? 1.0 : 0.0") != std::string::npos) ++f->count.calls["step"];
        }
        break;
      default:
        break;
    }
    return false;
  }

  void check_variable(CXCursor c) {
    const CXCursor parent = clang_getCursorSemanticParent(c);
    const bool namespace_scope =
        parent.kind == CXCursor_TranslationUnit || parent.kind == CXCursor_Namespace ||
        parent.kind == CXCursor_StructDecl || parent.kind == CXCursor_ClassDecl;
    const bool local_static = !namespace_scope && clang_Cursor_getStorageClass(c) == CX_SC_Static;
    if ((namespace_scope || local_static) && !deeply_const(clang_getCursorType(c)))
      violation(c, "global",
                std::string(local_static ? "static local" : "namespace-scope") + " variable '" +
                    str(clang_getCursorSpelling(c)) +
                    "' is mutable: kernels keep no state (make it const)");
  }

  void check_call(CXCursor c) {
    const CXCursor callee = clang_getCursorReferenced(c);
    if (clang_Cursor_isNull(callee) || clang_isInvalid(callee.kind)) {
      violation(c, "call", "call through a pointer or of an unknown function: '" + text(c) + "'");
      return;
    }
    const std::string name = str(clang_getCursorSpelling(callee));
    if (callee.kind == CXCursor_Constructor) {
      // an aggregate or a plain value built in place allocates nothing
      if (clang_isPODType(clang_getCursorType(c))) return;
      violation(c, "call",
                "constructor of '" + str(clang_getTypeSpelling(clang_getCursorType(c))) +
                    "': kernels build only plain values");
      return;
    }
    if (heap_functions().count(name) || name.rfind("operator new", 0) == 0 ||
        name.rfind("operator delete", 0) == 0) {
      violation(c, "heap", "call to '" + name + "': kernels do not allocate");
      return;
    }
    const CXCursor def = clang_getCursorDefinition(callee);
    const bool own = !clang_Cursor_isNull(def) && in_main(def);
    Function* f = current();
    if (own) {
      if (f) calls_.push_back({current_.back(), usr(def), c});
      return;
    }
    const bool system = clang_Location_isInSystemHeader(clang_getCursorLocation(callee)) != 0;
    if (!cmath_names().count(name) || !system) {
      violation(c, "call",
                "call to '" + name +
                    "': outside the whitelist (<cmath> and the functions defined in this file)");
      return;
    }
    if (!f || !is_floating(clang_getCursorType(c))) return;
    if (name == "sin" || name == "cos") {
      const CXCursor arg = clang_Cursor_getArgument(c, 0);
      auto& sc = f->trig[text(arg)];
      ++(name == "sin" ? sc.first : sc.second);
    } else {
      ++f->count.calls[name];
    }
  }

  // for (int i = A; i < B; ++i) with B a constant, i not written in the body
  void check_for(CXCursor c) {
    const std::vector<CXCursor> kids = children(c);
    if (kids.size() != 4) {
      violation(c, "loop", "for loop without an initialisation, a condition and an increment");
      return;
    }
    const std::vector<CXCursor> init = children(kids[0]);
    if (kids[0].kind != CXCursor_DeclStmt || init.size() != 1 || init[0].kind != CXCursor_VarDecl) {
      violation(c, "loop", "for loop: the initialisation must declare one counter");
      return;
    }
    const std::string counter = usr(init[0]);
    auto refers = [&](CXCursor e) {
      std::function<bool(CXCursor)> any = [&](CXCursor x) {
        if (x.kind == CXCursor_DeclRefExpr && usr(clang_getCursorReferenced(x)) == counter)
          return true;
        for (CXCursor k : children(x))
          if (any(k)) return true;
        return false;
      };
      return any(e);
    };
    const CXCursor cond = kids[1];
    bool bounded = false;
    if (cond.kind == CXCursor_BinaryOperator) {
      static const std::set<std::string> comparisons = {"<", "<=", ">", ">=", "!="};
      const std::vector<CXCursor> sides = children(cond);
      if (sides.size() == 2 && comparisons.count(binary_op(cond)))
        for (int s = 0; s < 2; ++s) {
          if (!refers(sides[s])) continue;
          CXEvalResult r = clang_Cursor_Evaluate(sides[1 - s]);
          if (r) {
            bounded = clang_EvalResult_getKind(r) == CXEval_Int && !refers(sides[1 - s]);
            clang_EvalResult_dispose(r);
          }
        }
    }
    if (!bounded) {
      violation(cond, "loop", "for loop: the condition must compare the counter with a constant");
      return;
    }
    const CXCursor inc = kids[2];
    const bool steps = (inc.kind == CXCursor_UnaryOperator &&
                        (unary_op(inc) == "++" || unary_op(inc) == "--") && refers(inc)) ||
                       (inc.kind == CXCursor_CompoundAssignOperator && refers(inc));
    if (!steps) {
      violation(inc, "loop", "for loop: the increment must step the counter");
      return;
    }
    // the body must not write the counter
    std::function<void(CXCursor)> writes = [&](CXCursor x) {
      const bool assign =
          x.kind == CXCursor_CompoundAssignOperator ||
          (x.kind == CXCursor_BinaryOperator && binary_op(x) == "=") ||
          (x.kind == CXCursor_UnaryOperator && (unary_op(x) == "++" || unary_op(x) == "--"));
      if (assign) {
        const std::vector<CXCursor> k = children(x);
        if (!k.empty() && k[0].kind == CXCursor_DeclRefExpr &&
            usr(clang_getCursorReferenced(k[0])) == counter) {
          violation(x, "loop", "for loop: the body writes its counter, the bound is not constant");
          return;
        }
        if (!k.empty() && k[0].kind == CXCursor_UnexposedExpr && refers(k[0]) &&
            children(k[0]).size() == 1 && children(k[0])[0].kind == CXCursor_DeclRefExpr) {
          violation(x, "loop", "for loop: the body writes its counter, the bound is not constant");
          return;
        }
      }
      for (CXCursor k : children(x)) writes(k);
    };
    writes(kids[3]);
  }

  // Tarjan's strongly connected components over the calls between functions of the file:
  // a component of two or more functions, or a function calling itself, is recursion.
  void find_recursion() {
    std::map<std::string, std::vector<const Call*>> out;
    for (const Call& c : calls_) out[c.caller].push_back(&c);
    std::map<std::string, int> index, low;
    std::vector<std::string> stack;
    std::set<std::string> on_stack;
    int next = 0;
    std::function<void(const std::string&)> visit = [&](const std::string& v) {
      index[v] = low[v] = next++;
      stack.push_back(v);
      on_stack.insert(v);
      for (const Call* c : out[v]) {
        if (!index.count(c->callee)) {
          visit(c->callee);
          low[v] = std::min(low[v], low[c->callee]);
        } else if (on_stack.count(c->callee)) {
          low[v] = std::min(low[v], index[c->callee]);
        }
      }
      if (low[v] != index[v]) return;
      std::set<std::string> component;
      for (std::string w; w != v;) {
        w = stack.back();
        stack.pop_back();
        on_stack.erase(w);
        component.insert(w);
      }
      for (const Call& c : calls_)
        if (component.count(c.caller) && component.count(c.callee))
          violation(c.at, "recursion",
                    "call to '" + functions_[c.callee].name + "' from '" +
                        functions_[c.caller].name + "' closes a cycle of calls (recursion)");
    };
    for (const auto& [usr_, fn] : functions_)
      if (!index.count(usr_)) visit(usr_);
  }

  CXTranslationUnit tu_;
  FileReport& report_;
  CXFile file_;
  std::vector<Token> tokens_;
  std::map<std::string, Function> functions_;  // USR -> function defined in the file
  std::vector<std::string> current_;           // enclosing function definitions
  std::vector<Call> calls_;                    // calls between functions of the file
};

}  // namespace

std::string Violation::str() const {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: [" + rule +
         "] " + message;
}

int FlopCount::total() const {
  int n = add + mul + div;
  for (const auto& [name, count] : calls) n += count;
  return n;
}

FileReport check_file(const std::string& path, const std::vector<std::string>& extra_args) {
  FileReport report;
  report.file = path;
  const std::string dir = std::filesystem::path(path).parent_path().string();
  std::vector<std::string> args = {"-x", "c++", "-std=c++17", "-I" + (dir.empty() ? "." : dir),
                                   "-Wno-pragma-once-outside-header"};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  CXIndex index = clang_createIndex(0, 0);
  CXTranslationUnit tu = nullptr;
  const CXErrorCode err =
      clang_parseTranslationUnit2(index, path.c_str(), argv.data(), static_cast<int>(argv.size()),
                                  nullptr, 0, CXTranslationUnit_KeepGoing, &tu);
  if (err != CXError_Success || !tu) {
    report.violations.push_back({path, 0, 0, "parse", "libclang could not parse the file"});
    clang_disposeIndex(index);
    return report;
  }
  for (unsigned i = 0, n = clang_getNumDiagnostics(tu); i < n; ++i) {
    CXDiagnostic d = clang_getDiagnostic(tu, i);
    if (clang_getDiagnosticSeverity(d) >= CXDiagnostic_Error) {
      CXFile f;
      unsigned line = 0, col = 0;
      clang_getSpellingLocation(clang_getDiagnosticLocation(d), &f, &line, &col, nullptr);
      report.violations.push_back({f ? str(clang_getFileName(f)) : path, line, col, "parse",
                                   str(clang_getDiagnosticSpelling(d))});
    }
    clang_disposeDiagnostic(d);
  }
  Walker(tu, report).run();
  clang_disposeTranslationUnit(tu);
  clang_disposeIndex(index);
  return report;
}

namespace {

FlopCount from_json(const nlohmann::json& j) {
  FlopCount c;
  c.add = j.at("add").get<int>();
  c.mul = j.at("mul").get<int>();
  c.div = j.at("div").get<int>();
  for (const auto& [name, n] : j.at("calls").items())
    if (n.get<int>() != 0) c.calls[name] = n.get<int>();
  return c;
}

std::string describe(const FlopCount& c) {
  std::ostringstream s;
  s << c.add << " add, " << c.mul << " mul, " << c.div << " div";
  for (const auto& [name, n] : c.calls) s << ", " << n << " " << name;
  return s.str();
}

}  // namespace

std::vector<std::string> compare_with_sidecar(const FileReport& report, const std::string& model,
                                              const std::string& json_path) {
  std::vector<std::string> problems;
  std::ifstream in(json_path);
  if (!in) return {json_path + ": cannot read the sidecar"};
  const nlohmann::json j = nlohmann::json::parse(in);
  std::vector<std::pair<std::string, FlopCount>> expected;
  for (const auto& k : j.at("kernels"))
    expected.push_back({model + "_" + k.at("name").get<std::string>(), from_json(k.at("ops"))});
  const auto& all = j.at("evaluate_all");
  expected.push_back({model + "_evaluate_all", from_json(all.at("ops"))});
  if (all.contains("ops_prepare"))
    expected.push_back({model + "_prepare", from_json(all.at("ops_prepare"))});
  if (all.contains("ops_per_call"))
    expected.push_back({model + "_evaluate_all_prepared", from_json(all.at("ops_per_call"))});
  for (const auto& [fn, want] : expected) {
    auto it = report.functions.find(fn);
    if (it == report.functions.end()) {
      problems.push_back(report.file + ": no function " + fn + " (the sidecar counts it)");
      continue;
    }
    if (!(it->second == want))
      problems.push_back(report.file + ": " + fn + ": counted " + describe(it->second) +
                         "; the sidecar " + json_path + " says " + describe(want));
  }
  return problems;
}

std::vector<std::string> check_model_dir(const std::string& dir, const std::string& model) {
  const std::string base = dir + "/" + model + "/" + model;
  std::vector<std::string> problems;
  for (const std::string ext : {".h", ".cpp"}) {
    const FileReport r = check_file(base + ext);
    for (const Violation& v : r.violations) problems.push_back(v.str());
    if (ext == ".cpp" && r.ok()) {
      // the batched sines of --vector-trig are computed once per lane in the emitted helper,
      // not once per use: their count is the helper's, not the compiler's (docs)
      if (r.functions.count("sincos4")) continue;
      for (const std::string& p : compare_with_sidecar(r, model, base + ".json"))
        problems.push_back(p);
    }
  }
  return problems;
}

}  // namespace sinew::embedded
