#!/usr/bin/env python3
"""SymPy peer of bench/compare: derive M and G of the planar n-link chain and emit C code.

    sympy_chain.py N OUTDIR      -> OUTDIR/sympy_chain_N.cpp, OUTDIR/sympy_chain_N.json

The chain is the one of make_chains.py (specs/bench/chain_N.yaml): relative joint angles
q_1..q_n, link i with mass m_i, length l_i, centre of mass c_i along the link and inertia I_i
about it, all symbols; gravity the number 9.81 along -y (folded, as in the Sinew spec).
Textbook Lagrangian, no hand simplification:

    theta_i = q_1 + ... + q_i
    x_i = sum_{a<i} l_a cos(theta_a) + c_i cos(theta_i),  y_i likewise with sin
    xd_i = sum_j dx_i/dq_j qd_j,  T = sum_i 1/2 m_i (xd_i^2 + yd_i^2) + 1/2 I_i (sum_{j<=i} qd_j)^2
    V = sum_i m_i g y_i,  M_jk = d^2 T / dqd_j dqd_k  (j <= k),  G_j = dV/dq_j

then sympy.cse over all outputs (the upper triangle of M and G together) and sympy's C
printer (C99CodePrinter, i.e. ccode) for every assignment. Two printer settings, both in
SymPy's favour and both what Sinew's lowering does too: integer powers x^k (k <= 8) print as
multiplications instead of pow(x, k), and rationals as double literals. The emitted function

    extern "C" void sympy_chain_MG(const double* q, const double* p, double* M, double* G)

reads p in the Sinew parameter order (m1, l1, c1, I1, m2, ...), writes M (n x n, row-major,
mirrored) and G (n).

The JSON holds the times (s) of the derivation, cse and printing, sympy.count_ops of the cse
output (replacement right-hand sides plus reduced expressions) and the sizes.
"""
import json
import os
import sys
import time

import sympy as sp
from sympy.printing.c import C99CodePrinter

G_NUM = 9.81


class Printer(C99CodePrinter):
    def _print_Pow(self, expr):
        b, e = expr.as_base_exp()
        if e.is_Integer and 1 < abs(int(e)) <= 8:
            k = abs(int(e))
            base = self.parenthesize(b, 100)  # atoms print bare, anything else in parentheses
            prod = "*".join([base] * k)
            return prod if e > 0 else f"1.0/({prod})"
        return super()._print_Pow(expr)

    def _print_Rational(self, expr):
        return repr(float(expr.p) / float(expr.q))


def derive(n):
    q = sp.symbols(f"q0:{n}")
    qd = sp.symbols(f"qd0:{n}")
    m = sp.symbols(f"m1:{n + 1}")
    l = sp.symbols(f"l1:{n + 1}")
    c = sp.symbols(f"c1:{n + 1}")
    I = sp.symbols(f"I1:{n + 1}")
    g = sp.Float(G_NUM)
    th = [sum(q[: i + 1]) for i in range(n)]
    T = 0
    V = 0
    for i in range(n):
        x = sum(l[a] * sp.cos(th[a]) for a in range(i)) + c[i] * sp.cos(th[i])
        y = sum(l[a] * sp.sin(th[a]) for a in range(i)) + c[i] * sp.sin(th[i])
        xd = sum(sp.diff(x, q[j]) * qd[j] for j in range(n))
        yd = sum(sp.diff(y, q[j]) * qd[j] for j in range(n))
        w = sum(qd[: i + 1])
        T += sp.Rational(1, 2) * m[i] * (xd**2 + yd**2) + sp.Rational(1, 2) * I[i] * w**2
        V += m[i] * g * y
    M = {(j, k): sp.diff(T, qd[j], qd[k]) for j in range(n) for k in range(j, n)}
    G = [sp.diff(V, q[j]) for j in range(n)]
    params = []
    for i in range(n):
        params += [m[i], l[i], c[i], I[i]]
    return q, params, M, G


def main():
    n = int(sys.argv[1])
    outdir = sys.argv[2]
    os.makedirs(outdir, exist_ok=True)
    t0 = time.perf_counter()
    q, params, M, G = derive(n)
    t1 = time.perf_counter()
    keys = sorted(M)
    outs = [M[k] for k in keys] + G
    repl, reduced = sp.cse(outs)
    t2 = time.perf_counter()
    ops_cse = int(sp.count_ops([r for _, r in repl]) + sp.count_ops(reduced))

    pr = Printer()
    sub = {s: sp.Symbol(f"q[{i}]") for i, s in enumerate(q)}
    sub.update({s: sp.Symbol(f"p[{i}]") for i, s in enumerate(params)})
    lines = []
    for s, r in repl:
        lines.append(f"  const double {s} = {pr.doprint(r.xreplace(sub))};")
    for (j, k), e in zip(keys, reduced[: len(keys)]):
        lines.append(f"  M[{j * n + k}] = {pr.doprint(e.xreplace(sub))};")
    for j, e in enumerate(reduced[len(keys):]):
        lines.append(f"  G[{j}] = {pr.doprint(e.xreplace(sub))};")
    for j, k in keys:
        if j != k:
            lines.append(f"  M[{k * n + j}] = M[{j * n + k}];")
    body = "\n".join(lines)
    src = (
        f"// sympy_chain_{n}.cpp: M and G of the planar {n}-link chain, written by\n"
        f"// bench/compare/sympy_chain.py (SymPy {sp.__version__}: Lagrangian, cse, C99 printer).\n"
        "#include <cmath>\n\n"
        'extern "C" void sympy_chain_MG(const double* q, const double* p, double* M, double* G) {\n'
        f"{body}\n}}\n"
    )
    t3 = time.perf_counter()
    cpp = os.path.join(outdir, f"sympy_chain_{n}.cpp")
    with open(cpp, "w") as f:
        f.write(src)
    info = {
        "n": n,
        "sympy_version": sp.__version__,
        "derive_lagrangian_s": t1 - t0,
        "cse_s": t2 - t1,
        "print_s": t3 - t2,
        "derive_s_internal": t3 - t0,
        "count_ops": ops_cse,
        "cse_replacements": len(repl),
        "cpp": cpp,
        "cpp_bytes": len(src),
    }
    with open(os.path.join(outdir, f"sympy_chain_{n}.json"), "w") as f:
        json.dump(info, f, indent=1)


if __name__ == "__main__":
    main()
