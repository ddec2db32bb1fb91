#!/usr/bin/python3
"""The finger of tests/specs/finger.yaml in two configurations, drawn from its kernels:
the cable over both pulleys, and the cable that has left them (docs/spec.md, "Lift-off").

    /usr/bin/python3 examples/plot_lift_off.py SINEW OUT.png

SINEW is the sinew executable (build/sinew); it evaluates joint_positions, pulley_centers,
cable_segments, cable_wrap_angles and cable_lengths at each configuration. The finger
hangs (gravity along +y), so the drawing puts +y down.
"""
import json
import math
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "sinew"
import matplotlib.pyplot as plt  # noqa: E402

SPEC = "tests/specs/finger.yaml"
STATES = [((0.4, 0.5), "q = (0.4, 0.5): on both pulleys"),
          ((-0.4, -0.3), "q = (-0.4, -0.3): left both")]


def kernel(sinew, name, q):
    out = subprocess.run([sinew, "eval", SPEC, name, "--json", "--q",
                          ",".join(repr(v) for v in q)],
                         check=True, capture_output=True, text=True).stdout
    value = json.loads(out)["value"]
    return value


def draw(ax, sinew, q, title):
    joints = kernel(sinew, "joint_positions", q)
    pulleys = kernel(sinew, "pulley_centers", q)
    segments = kernel(sinew, "cable_segments", q)
    wraps = kernel(sinew, "cable_wrap_angles", q)
    length = kernel(sinew, "cable_lengths", q)[0]
    # links: ground -> q1 axis (origin) -> q2 axis -> tip (the cable's end on the distal link)
    tip = segments[-1][2:]
    xs = [0.0] + [j[0] for j in joints]
    ys = [0.0] + [j[1] for j in joints]
    ax.plot(xs + [tip[0]], ys + [tip[1]], color="0.55", lw=5,
            solid_capstyle="round", zorder=1)
    label = []
    for (cx, cy, r), name, w in zip(pulleys, ["p0", "p1"], wraps):
        ax.add_patch(plt.Circle((cx, cy), r, fill=False, lw=1.2,
                                color="black" if w > 0 else "0.6", zorder=2))
        ax.text(cx - r - 0.002, cy, name, fontsize=8, ha="right", va="center")
        label.append(f"{name}: wrap angle {w:+.2f} rad ({'touching' if w > 0 else 'left'})")
    ax.text(0.03, 0.04, "\n".join(label), transform=ax.transAxes, fontsize=7.5, va="bottom")
    pieces = [s for s in segments if math.hypot(s[2] - s[0], s[3] - s[1]) > 1e-12]
    for s in pieces:
        ax.plot([s[0], s[2]], [s[1], s[3]], color="tab:red", lw=1.6, zorder=3)
    # arcs where consecutive pieces do not meet: on the pulley nearest their ends
    for a, b in zip(pieces, pieces[1:]):
        if math.hypot(b[0] - a[2], b[1] - a[3]) < 1e-12:
            continue
        cx, cy, r = min(pulleys, key=lambda p: math.hypot(p[0] - a[2], p[1] - a[3]))
        t0 = math.atan2(a[3] - cy, a[2] - cx)
        t1 = math.atan2(b[1] - cy, b[0] - cx)
        while t1 < t0:
            t1 += 2 * math.pi
        n = 30
        ax.plot([cx + r * math.cos(t0 + (t1 - t0) * k / n) for k in range(n + 1)],
                [cy + r * math.sin(t0 + (t1 - t0) * k / n) for k in range(n + 1)],
                color="tab:red", lw=1.6, zorder=3)
    anchor = segments[0][:2]
    ax.plot(*anchor, marker="s", color="black", ms=4, zorder=4)
    ax.set_title(f"{title}\ncable length {1000 * length:.2f} mm", fontsize=9)
    ax.set_aspect("equal")
    ax.set_xlim(-0.06, 0.06)
    ax.set_ylim(0.115, -0.04)  # +y down: the finger hangs
    ax.set_xlabel("x (m)", fontsize=8)
    ax.tick_params(labelsize=7)


def main():
    if len(sys.argv) != 3:
        print("usage: plot_lift_off.py SINEW OUT.png", file=sys.stderr)
        sys.exit(2)
    fig, axes = plt.subplots(1, 2, figsize=(6.4, 3.9))
    for ax, (q, title) in zip(axes, STATES):
        draw(ax, sys.argv[1], q, title)
    axes[0].set_ylabel("y (m), down", fontsize=8)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=150, metadata={"Software": None})
    print("wrote " + sys.argv[2], file=sys.stderr)


if __name__ == "__main__":
    main()
