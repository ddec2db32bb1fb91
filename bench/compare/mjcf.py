#!/usr/bin/env python3
"""MuJoCo peer of bench/compare: the planar n-link chain of make_chains.py as MJCF.

    mjcf.py N OUT.xml

MuJoCo's z is up, so Sinew's planar (x, y) is MuJoCo's (x, z): every hinge turns about -y,
which takes +x towards +z for a positive angle, as Sinew's counter-clockwise angle takes +x
towards +y. Body i sits at [l_{i-1}, 0, 0] in its parent with its hinge at its origin, an
explicit <inertial> (mass m_i at [c_i, 0, 0], diaginertia I_i I_i I_i: only the moment about
the hinge axis matters), no geoms (so no collisions), no damping, armature, friction loss,
springs or limits; gravity 0 0 -9.81. The numbers are make_chains.defaults(i) printed as in
the YAML specs (%.4g), so MuJoCo and Sinew see the same values.
"""
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_chains import G, defaults  # noqa: E402


def mjcf_text(n):
    lines = [
        f'<mujoco model="chain_{n}">',
        '  <compiler angle="radian" inertiafromgeom="false"/>',
        f'  <option gravity="0 0 -{G}" timestep="0.001">',
        '    <flag contact="disable"/>',
        "  </option>",
        "  <worldbody>",
    ]
    indent = "    "
    prev_l = None
    for i in range(1, n + 1):
        d = defaults(i)
        pos = "0 0 0" if prev_l is None else f"{prev_l:.4g} 0 0"
        lines.append(f'{indent}<body name="link{i}" pos="{pos}">')
        lines.append(f'{indent}  <joint name="q{i}" type="hinge" axis="0 -1 0" pos="0 0 0" '
                     'damping="0" armature="0" frictionloss="0" stiffness="0" limited="false"/>')
        lines.append(f'{indent}  <inertial pos="{d["c"]:.4g} 0 0" mass="{d["m"]:.4g}" '
                     f'diaginertia="{d["I"]:.4g} {d["I"]:.4g} {d["I"]:.4g}"/>')
        indent += "  "
        prev_l = float(f"{d['l']:.4g}")
    for i in range(n, 0, -1):
        indent = indent[:-2]
        lines.append(f"{indent}</body>")
    lines += ["  </worldbody>", "</mujoco>"]
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    n = int(sys.argv[1])
    with open(sys.argv[2], "w") as f:
        f.write(mjcf_text(n))
