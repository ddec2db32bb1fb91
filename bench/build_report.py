#!/usr/bin/env python3
"""Where a build's time went: the slowest compile and link steps of a build tree.

  bench/build_report.py BUILD_DIR [--top N] [--cpu LOG]

Reads BUILD_DIR/.ninja_log (wall seconds per step, as ninja measured them; of the last build
of each output only). With --cpu LOG, reads the log that the launcher bench/timecc writes
(user + sys CPU seconds per step), which stays meaningful on a loaded machine where wall
times are not. Prints the N slowest translation units and link steps, and totals per target.
"""
import argparse
import collections
import os


def ninja_steps(build_dir):
    """{output: wall seconds} of the newest build of each output in .ninja_log."""
    steps = {}
    with open(os.path.join(build_dir, ".ninja_log")) as f:
        for line in f:
            if line.startswith("#"):
                continue
            start, end, _mtime, output, _hash = line.rstrip("\n").split("\t")
            steps[output] = (int(end) - int(start)) / 1000.0
    return steps


def cpu_steps(log):
    """{output: cpu seconds} from the launcher's log ("user sys wall output" per line)."""
    steps = {}
    with open(log) as f:
        for line in f:
            parts = line.split()
            if len(parts) < 4 or not parts[0].replace(".", "").isdigit():
                continue  # the exit-status lines /usr/bin/time adds for failed steps
            user, sys_, _wall, output = float(parts[0]), float(parts[1]), parts[2], parts[3]
            steps[os.path.normpath(output)] = steps.get(os.path.normpath(output), 0) + user + sys_
    return steps


def kind(output):
    return "compile" if output.endswith(".o") or output.endswith(".gch") else "link"


def target(output):
    # CMakeFiles/<target>.dir/... for objects, the file itself for links
    parts = output.split("/")
    for p in parts:
        if p.endswith(".dir"):
            return p[:-4]
    return parts[-1]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build_dir")
    ap.add_argument("--top", type=int, default=20)
    ap.add_argument("--cpu", help="CPU log of bench/timecc")
    a = ap.parse_args()
    steps = cpu_steps(a.cpu) if a.cpu else ninja_steps(a.build_dir)
    unit = "cpu s" if a.cpu else "wall s"
    steps = {k: v for k, v in steps.items() if not k.endswith((".ninja", "build.ninja"))}
    for what in ("compile", "link"):
        rows = sorted(((v, k) for k, v in steps.items() if kind(k) == what), reverse=True)
        total = sum(v for v, _ in rows)
        print(f"{what}: {len(rows)} steps, {total:.0f} {unit} in all; the {a.top} slowest:")
        for v, k in rows[: a.top]:
            print(f"  {v:7.1f}  {k}")
    per_target = collections.defaultdict(float)
    for k, v in steps.items():
        per_target[target(k)] += v
    print(f"per target ({unit}):")
    for k, v in sorted(per_target.items(), key=lambda kv: -kv[1]):
        print(f"  {v:7.1f}  {k}")
    print(f"all steps: {sum(steps.values()):.0f} {unit}")


if __name__ == "__main__":
    main()
