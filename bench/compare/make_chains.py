#!/usr/bin/env python3
"""Write the planar n-link chain specs specs/bench/chain_N.yaml used by bench/compare/run.

Chain (the same in the SymPy and MuJoCo peers, bench/compare/sympy_chain.py and mjcf.py):
link i (1-based) hangs from link i-1 (link 0 = ground) by a revolute joint q_i about z at
the distal end of link i-1 ([l_{i-1}, 0] in its frame; the first joint at the origin). q_i
is the angle of link i relative to link i-1. Link i has mass m_i, centre of mass [c_i, 0]
in its own frame and inertia I_i about the com. All of m_i, l_i, c_i, I_i are
`symbolic: true` (kernel inputs p[]); gravity is the number 9.81 along -y (folded).
The tip point of the last link makes its length l_n part of the model.
"""
import argparse
import os

NS = [3, 5, 7, 9, 12, 15]
G = 9.81


def defaults(i):
    """Parameter defaults of link i (1-based): distinct values, no accidental symmetry."""
    l = 0.30 + 0.02 * i
    return {"m": 1.0 + 0.1 * i, "l": l, "c": 0.45 * l, "I": 0.01 + 0.001 * i}


def spec_text(n):
    out = [
        f"# planar {n}-link pendulum chain for bench/compare (written by bench/compare/make_chains.py)",
        f"model: chain_{n}",
        "planar: true",
        f"gravity: [0, -{G}]",
        "",
        "parameters:",
    ]
    for i in range(1, n + 1):
        d = defaults(i)
        out.append(f"  m{i}: {{value: {d['m']:.4g}, symbolic: true, unit: kg}}")
        out.append(f"  l{i}: {{value: {d['l']:.4g}, symbolic: true, unit: m}}")
        out.append(f"  c{i}: {{value: {d['c']:.4g}, symbolic: true, unit: m}}")
        out.append(f"  I{i}: {{value: {d['I']:.4g}, symbolic: true, unit: kg*m^2}}")
    out += ["", "bodies:"]
    for i in range(1, n + 1):
        parent = "ground" if i == 1 else f"link{i - 1}"
        at = "[0, 0]" if i == 1 else f"[l{i - 1}, 0]"
        out.append(f"  - name: link{i}")
        out.append(f"    parent: {parent}")
        out.append(f"    joint: {{name: q{i}, at: {at}}}")
        out.append(f"    mass: m{i}")
        out.append(f"    com: [c{i}, 0]")
        out.append(f"    inertia: I{i}")
        if i == n:
            out.append(f"    points: {{tip: [l{i}, 0]}}")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("--out", default=os.path.join(here, "..", "..", "specs", "bench"))
    ap.add_argument("n", nargs="*", type=int, default=NS)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    for n in a.n:
        path = os.path.join(a.out, f"chain_{n}.yaml")
        text = spec_text(n)
        old = open(path).read() if os.path.exists(path) else None
        if old != text:
            with open(path, "w") as f:
                f.write(text)


if __name__ == "__main__":
    main()
