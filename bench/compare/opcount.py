"""One operation counter for the emitted C/C++ of both Sinew and SymPy (bench/compare).

count_c_ops(body) counts, in straight-line C code (one function body):
  add   binary + and -, and unary minus (as Sinew's sidecar: subtractions and negations are adds)
  mul   *
  div   /
  calls one per call of a math function, except that sin(x) and cos(x) of the same argument
        text count once, as `sincos` (gcc -O2 merges them into one sincos() call; Sinew's
        sidecar counts a pair the same way)
Comments, number literals (including their exponent signs) and array indices are not
operations. For Sinew's kernels this reproduces the `ops.total` of the generated JSON sidecar
exactly (bench/compare/run checks it for every kernel it counts), so SymPy's code is counted
by the rule Sinew uses for its own.
"""
import re

_FUNCS = ("sin", "cos", "tan", "asin", "acos", "atan", "atan2", "exp", "log", "sqrt", "pow",
          "fabs", "abs", "sincos")
_LIT = re.compile(r"(?<![\w\]])(?:\d+\.\d*|\.\d+|\d+)(?:[eE][+-]?\d+)?")
_CALL = re.compile(r"\b(?:std::)?(" + "|".join(_FUNCS) + r")\s*\(")


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def function_body(source, name):
    """The text between the braces of function `name` in source."""
    m = re.search(r"\b" + re.escape(name) + r"\s*\(", source)
    if not m:
        raise KeyError(name)
    i = source.index("{", m.end())
    depth = 0
    for j in range(i, len(source)):
        if source[j] == "{":
            depth += 1
        elif source[j] == "}":
            depth -= 1
            if depth == 0:
                return source[i + 1:j]
    raise ValueError(f"unbalanced braces in {name}")


def _arg(text, start):
    """The argument text of a call whose '(' is at text[start - 1]."""
    depth = 1
    for j in range(start, len(text)):
        if text[j] == "(":
            depth += 1
        elif text[j] == ")":
            depth -= 1
            if depth == 0:
                return text[start:j]
    return text[start:]


def count_c_ops(body):
    text = strip_comments(body)
    text = re.sub(r"\(void\)\s*\w+\s*;", " ", text)
    calls = {}
    sin_args, cos_args = [], []
    for m in _CALL.finditer(text):
        f = m.group(1)
        a = re.sub(r"\s+", "", _arg(text, m.end()))
        if f == "sin":
            sin_args.append(a)
        elif f == "cos":
            cos_args.append(a)
        else:
            calls[f] = calls.get(f, 0) + 1
    cos_left = list(cos_args)
    pairs = 0
    sin_alone = 0
    for a in sin_args:
        if a in cos_left:
            cos_left.remove(a)
            pairs += 1
        else:
            sin_alone += 1
    if pairs:
        calls["sincos"] = calls.get("sincos", 0) + pairs
    if sin_alone:
        calls["sin"] = calls.get("sin", 0) + sin_alone
    if cos_left:
        calls["cos"] = calls.get("cos", 0) + len(cos_left)
    # arithmetic: drop index brackets and literals, then count operator characters
    t = re.sub(r"\[[^\]]*\]", "", text)
    t = _LIT.sub("0", t)
    t = t.replace("->", " ")
    add = t.count("+") + t.count("-")
    mul = t.count("*")
    div = t.count("/")
    # declarations like `double* out` never occur in bodies of either code; guard anyway
    mul -= len(re.findall(r"\bdouble\s*\*", t))
    total = add + mul + div + sum(calls.values())
    return {"add": add, "mul": mul, "div": div, "calls": calls, "total": total}
