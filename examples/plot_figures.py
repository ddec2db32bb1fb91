#!/usr/bin/python3
"""Draw the figures of a `sinew reproduce` run from its JSON description.

usage: /usr/bin/python3 examples/plot_figures.py FIGURES_JSON OUT_DIR

Writes OUT_DIR/<id>.png (200 dpi) and OUT_DIR/<id>.pdf for every figure and prints
one line per file to stderr. A malformed description prints which figure and which
key is wrong and exits 2. The input format is documented in docs/figures.md.

Runs on Debian's python3 with python3-matplotlib and python3-numpy only; the
interpreter is pinned because a pyenv `python3` on PATH may lack matplotlib.
"""

import json
import math
import os
import sys

import matplotlib
import matplotlib.colors

matplotlib.use("Agg")  # no display on build machines

import matplotlib.pyplot as plt  # noqa: E402  (must follow the backend choice)
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

EXIT_BAD_INPUT = 2
PNG_DPI = 200
MM_PER_M = 1000.0

# pose drawing styles; "reference" recedes so the "main" pose reads first
POSE_STYLES = {
    "main": dict(bone="black", cable="#d62728", pulley="0.45", joint_face="white",
                 com="black", linestyle="-", zorder=3),
    "reference": dict(bone="0.62", cable="0.62", pulley="0.72", joint_face="white",
                      com="0.62", linestyle="--", zorder=2),
}
SERIES_STYLES = ("line", "points", "dashed")
POSE_LAYOUTS = ("overlay", "grid")
GRID_MAX_COLS = 4
LEGEND_INSIDE_MAX = 4  # a panel legend with more entries goes outside, right of the axes


class InputError(Exception):
    """A malformed figure description; the message names the figure and the key."""


def configure_matplotlib():
    """Fixes fonts, sizes and hashes so reruns give identical files."""
    matplotlib.rcParams.update({
        "svg.hashsalt": "sinew",
        "font.family": "DejaVu Sans",  # ships with matplotlib: same glyphs everywhere
        "mathtext.fontset": "dejavusans",
        "font.size": 9,
        "axes.titlesize": 9,
        "axes.labelsize": 9,
        "xtick.labelsize": 8,
        "ytick.labelsize": 8,
        "legend.fontsize": 7.5,
        "figure.titlesize": 10,
        "axes.linewidth": 0.8,
        "axes.grid": False,
        "grid.color": "0.88",
        "grid.linewidth": 0.5,
        "legend.frameon": True,
        "legend.framealpha": 0.9,
        "legend.edgecolor": "0.8",
        "pdf.fonttype": 42,  # embed TrueType so text stays editable in the PDF
        "savefig.bbox": "tight",
        "savefig.pad_inches": 0.03,
        "axes.prop_cycle": matplotlib.cycler(color=[
            "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b",
            "#e377c2", "#17becf"]),
    })


# ---------------------------------------------------------------------------
# input checking: every accessor names the figure and the path to the key

class Node:
    """A JSON object plus where it sits, so errors can say `fig05: poses[1].lines`."""

    def __init__(self, value, fig, path):
        self.value = value
        self.fig = fig
        self.path = path

    def where(self, key=None):
        return ".".join(p for p in (self.path, key) if p)

    def fail(self, what, key=None):
        where = self.where(key)
        raise InputError(f"figure '{self.fig}': " + (f"{where}: {what}" if where else what))

    def raw(self, key, default=None, required=False):
        if not isinstance(self.value, dict):
            self.fail("expected an object")
        if key not in self.value:
            if required:
                self.fail(f"missing key '{key}'")
            return default
        return self.value[key]

    def objects(self, key, required=True):
        """A list of objects under key, each wrapped as a Node."""
        items = self.raw(key, [], required)
        if not isinstance(items, list):
            self.fail("expected a list", key)
        nodes = []
        for i, item in enumerate(items):
            node = Node(item, self.fig, f"{self.where(key)}[{i}]")
            if not isinstance(item, dict):
                node.fail("expected an object")
            nodes.append(node)
        return nodes

    def string(self, key, default=None, required=False, choices=None):
        value = self.raw(key, default, required)
        if value is None:
            return value
        if not isinstance(value, str):
            self.fail("expected a string", key)
        if choices and value not in choices:
            self.fail(f"'{value}' is not one of {', '.join(choices)}", key)
        return value

    def number(self, key, default=None, required=False):
        value = self.raw(key, default, required)
        if value is None:
            return value
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail("expected a number", key)
        return float(value)

    def boolean(self, key, default=False):
        value = self.raw(key, default)
        if not isinstance(value, bool):
            self.fail("expected true or false", key)
        return value

    def rows(self, key, width, required=False):
        """A list of fixed-width numeric rows as an (n, width) array, in SI units."""
        value = self.raw(key, [], required)
        if value is None:
            value = []
        if not isinstance(value, list):
            self.fail(f"expected a list of [{width} numbers]", key)
        for i, row in enumerate(value):
            if (not isinstance(row, list) or len(row) != width
                    or not all(_is_number(v) and math.isfinite(v) for v in row)):
                self.fail(f"entry {i} must be a list of {width} finite numbers", key)
        return np.array(value, dtype=float).reshape(-1, width)

    def color(self, key):
        """An optional matplotlib colour ('#d62728', 'C1', '0.5', 'navy')."""
        value = self.string(key)
        if value is not None and not matplotlib.colors.is_color_like(value):
            self.fail(f"'{value}' is not a colour", key)
        return value

    def vector(self, key, allow_null=False, required=False):
        """A numeric list; null becomes NaN where allowed (failed solves are gaps)."""
        value = self.raw(key, [], required)
        if not isinstance(value, list):
            self.fail("expected a list of numbers", key)
        out = []
        for i, v in enumerate(value):
            if v is None and allow_null:
                out.append(math.nan)
            elif _is_number(v):
                out.append(float(v))
            else:
                self.fail(f"entry {i} is not a number"
                          + (" or null" if allow_null else ""), key)
        return np.array(out, dtype=float)

    def point(self, key, width=2, required=False):
        value = self.raw(key, None, required)
        if value is None:
            return None
        if (not isinstance(value, list) or len(value) != width
                or not all(_is_number(v) and math.isfinite(v) for v in value)):
            self.fail(f"expected a list of {width} finite numbers", key)
        return np.array(value, dtype=float)


def _is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


# ---------------------------------------------------------------------------
# poses

class Pose:
    """One drawn configuration, converted to mm."""

    def __init__(self, node):
        self.label = node.string("label", "")
        self.style = node.string("style", "main", choices=tuple(POSE_STYLES))
        self.color = node.color("color")  # optional override of the bone colour
        self.lines = node.rows("lines", 4, required=True) * MM_PER_M
        if not len(self.lines):
            node.fail("must hold at least one segment", "lines")
        self.joints = node.rows("joints", 2) * MM_PER_M
        self.pulleys = node.rows("pulleys", 3) * MM_PER_M
        if (self.pulleys[:, 2] <= 0.0).any():
            node.fail("radius must be positive", "pulleys")
        self.cable_segments = node.rows("cable_segments", 4) * MM_PER_M
        arcs = node.rows("cable_arcs", 5)
        if (arcs[:, 2] <= 0.0).any():
            node.fail("radius must be positive", "cable_arcs")
        arcs[:, :3] *= MM_PER_M  # angles stay in rad
        self.cable_arcs = arcs
        com = node.point("com")
        self.com = None if com is None else com * MM_PER_M
        support = node.point("support")
        if support is not None and support[0] > support[1]:
            node.fail("x_min must not exceed x_max", "support")
        self.support = None if support is None else support * MM_PER_M
        self.text = node.string("text")

    def extent(self, ground=True):
        """(xmin, xmax, ymin, ymax) of everything drawn, ground level included if drawn."""
        xs = [self.lines[:, 0], self.lines[:, 2], self.joints[:, 0],
              self.cable_segments[:, 0], self.cable_segments[:, 2],
              self.pulleys[:, 0] - self.pulleys[:, 2], self.pulleys[:, 0] + self.pulleys[:, 2]]
        ys = [self.lines[:, 1], self.lines[:, 3], self.joints[:, 1],
              self.cable_segments[:, 1], self.cable_segments[:, 3],
              self.pulleys[:, 1] - self.pulleys[:, 2], self.pulleys[:, 1] + self.pulleys[:, 2],
              np.zeros(1 if ground else 0)]
        if self.com is not None:
            xs.append(self.com[:1])
            ys.append(self.com[1:])
        if self.support is not None:
            xs.append(self.support)
        x = np.concatenate(xs)
        y = np.concatenate(ys)
        return x.min(), x.max(), y.min(), y.max()


def arc_points(x, y, r, theta0, theta1):
    """Points of the counter-clockwise arc from theta0 to theta1 (rad)."""
    sweep = (theta1 - theta0) % (2.0 * math.pi)
    if sweep == 0.0 and theta1 != theta0:
        sweep = 2.0 * math.pi  # a full wrap
    n = max(8, int(64 * sweep / (2.0 * math.pi)) + 2)
    t = theta0 + np.linspace(0.0, sweep, n)
    return x + r * np.cos(t), y + r * np.sin(t)


def draw_pose(ax, pose):
    st = POSE_STYLES[pose.style]
    ls, z = st["linestyle"], st["zorder"]
    bone = pose.color or st["bone"]
    for p in pose.pulleys:
        ax.add_patch(Circle((p[0], p[1]), p[2], fill=False, edgecolor=st["pulley"],
                            linewidth=0.8, linestyle=ls, zorder=z))
    for x0, y0, x1, y1 in pose.lines:
        ax.plot([x0, x1], [y0, y1], color=bone, linewidth=2.0, linestyle=ls,
                solid_capstyle="round", zorder=z + 0.1)
    for x0, y0, x1, y1 in pose.cable_segments:
        ax.plot([x0, x1], [y0, y1], color=st["cable"], linewidth=1.2, linestyle=ls,
                zorder=z + 0.2)
    for arc in pose.cable_arcs:
        ax.plot(*arc_points(*arc), color=st["cable"], linewidth=1.2, linestyle=ls,
                zorder=z + 0.2)
    if len(pose.joints):
        ax.plot(pose.joints[:, 0], pose.joints[:, 1], linestyle="none", marker="o",
                markersize=4.0, markerfacecolor=st["joint_face"], markeredgecolor=bone,
                markeredgewidth=1.0, zorder=z + 0.3)
    if pose.support is not None:
        ax.plot(pose.support, [0.0, 0.0], color="0.15" if pose.style == "main" else "0.55",
                linewidth=4.0, solid_capstyle="butt", zorder=z + 0.05)
    if pose.com is not None:
        cx, cy = pose.com
        ax.plot([cx, cx], [cy, 0.0], color=st["com"], linewidth=0.7, linestyle=":",
                zorder=z + 0.05)
        ax.plot([cx], [cy], linestyle="none", marker="o", markersize=6.0,
                markerfacecolor=st["com"], markeredgecolor=st["com"], zorder=z + 0.4)


def pose_limits(poses, ground=True):
    """Shared (xlim, ylim) with a margin, so grid panels compare directly."""
    ext = np.array([p.extent(ground) for p in poses])
    xmin, xmax = ext[:, 0].min(), ext[:, 1].max()
    ymin, ymax = ext[:, 2].min(), ext[:, 3].max()
    span = max(xmax - xmin, ymax - ymin, 1e-9)
    m = 0.07 * span
    # room below the ground line for its hatching
    return (xmin - m, xmax + m), ((min(ymin, 0.0) if ground else ymin) - m, ymax + m)


def draw_ground(ax, xlim, ylim):
    depth = 0.5 * (0.0 - ylim[0])
    ax.axhline(0.0, color="black", linewidth=0.8, zorder=1)
    ax.fill_between(xlim, [-depth, -depth], [0.0, 0.0], facecolor="none",
                    edgecolor="0.6", hatch="////", linewidth=0.0, zorder=0.5)


def setup_pose_axes(ax, xlim, ylim, xlabel=True, ylabel=True, ground=True):
    ax.set_xlim(xlim)
    ax.set_ylim(ylim)
    ax.set_aspect("equal", adjustable="box")
    if ground:
        draw_ground(ax, xlim, ylim)
    if xlabel:
        ax.set_xlabel("x (mm)")
    if ylabel:
        ax.set_ylabel("y (mm)")
    ax.tick_params(direction="out", length=3)


def pose_legend_handle(pose):
    st = POSE_STYLES[pose.style]
    label = pose.label
    if pose.text:
        label = f"{label} ({pose.text})" if label else pose.text
    return Line2D([], [], color=pose.color or st["bone"], linewidth=2.0,
                  linestyle=st["linestyle"], marker="o", markersize=4.0,
                  markerfacecolor=st["joint_face"], label=label)


def figure_poses(fig_node, title):
    layout = fig_node.string("layout", "overlay", choices=POSE_LAYOUTS)
    nodes = fig_node.objects("poses")
    if not nodes:
        fig_node.fail("must hold at least one pose", "poses")
    poses = [Pose(n) for n in nodes]
    ground = fig_node.boolean("ground", True)
    xlim, ylim = pose_limits(poses, ground)
    aspect = (ylim[1] - ylim[0]) / (xlim[1] - xlim[0])

    if layout == "overlay":
        width = 4.0
        fig, ax = plt.subplots(figsize=(width, min(max(width * aspect, 2.0), 5.5)))
        # reference poses first so the main pose is drawn on top
        for pose in sorted(poses, key=lambda p: POSE_STYLES[p.style]["zorder"]):
            draw_pose(ax, pose)
        setup_pose_axes(ax, xlim, ylim, ground=ground)
        handles = [pose_legend_handle(p) for p in poses if p.label or p.text]
        if handles:
            # above the axes: inside it would hide part of a tall leg
            ax.legend(handles=handles, loc="lower center", bbox_to_anchor=(0.5, 1.0),
                      ncol=min(len(handles), 2), frameon=False, handlelength=2.6)
        if title:
            fig.suptitle(title)
        fig.tight_layout()
        return fig

    columns = fig_node.number("columns")
    if columns is not None and (columns != int(columns) or not 1 <= columns <= GRID_MAX_COLS):
        fig_node.fail(f"must be a whole number from 1 to {GRID_MAX_COLS}", "columns")
    rows = math.ceil(len(poses) / (int(columns) if columns else GRID_MAX_COLS))
    cols = math.ceil(len(poses) / rows)  # balance: 5 poses -> 2 x 3, not 4 + 1
    panel_w = 6.8 / cols if cols > 1 else 3.0
    panel_h = min(max(panel_w * aspect, 1.5), 4.0)
    fig, axes = plt.subplots(rows, cols, figsize=(cols * panel_w, rows * panel_h + 0.4),
                             sharex=True, sharey=True, squeeze=False)
    for i, ax in enumerate(axes.flat):
        if i >= len(poses):
            ax.set_visible(False)
            continue
        pose = poses[i]
        r, c = divmod(i, cols)
        last_in_col = (r + 1) * cols + c >= len(poses)
        draw_pose(ax, pose)
        setup_pose_axes(ax, xlim, ylim, xlabel=last_in_col, ylabel=(c == 0), ground=ground)
        if last_in_col:
            ax.xaxis.set_tick_params(labelbottom=True)
        # the annotation goes under the label: inside the axes it would cover the pose
        heading = "\n".join(t for t in (pose.label, pose.text) if t)
        if heading:
            ax.set_title(heading)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return fig


# ---------------------------------------------------------------------------
# curves

def draw_series(ax, node):
    x = node.vector("x", required=True)
    y = node.vector("y", allow_null=True, required=True)
    if len(x) != len(y):
        node.fail(f"x has {len(x)} values but y has {len(y)}")
    style = node.string("style", "line", choices=SERIES_STYLES)
    label = node.string("label", "")
    kw = dict(label=label or None)
    color = node.color("color")
    if color:
        kw["color"] = color
    if style == "points":
        ax.plot(x, y, linestyle="none", marker="o", markersize=3.0, **kw)
    else:
        (line,) = ax.plot(x, y, linewidth=1.3, linestyle="--" if style == "dashed" else "-",
                          **kw)
        # a value between two gaps has no neighbour to join: mark it or it vanishes
        lone = isolated(y)
        if lone.any():
            ax.plot(x[lone], y[lone], linestyle="none", marker="o", markersize=2.5,
                    color=line.get_color())
    return 1 if label else 0


def isolated(y):
    """Mask of finite values whose neighbours are both missing (NaN) or absent."""
    ok = np.isfinite(y)
    padded = np.concatenate(([False], ok, [False]))
    return ok & ~padded[:-2] & ~padded[2:]


def draw_panel(ax, node):
    labelled = sum(draw_series(ax, s) for s in node.objects("series"))
    for v in node.vector("hlines"):
        ax.axhline(v, color="0.35", linewidth=0.7, zorder=1)
    for m in node.objects("markers", required=False):
        mx = m.number("x", required=True)
        my = m.number("y", required=True)
        label = m.string("label", "")
        ax.plot([mx], [my], linestyle="none", marker="*", markersize=9.0,
                markerfacecolor="gold", markeredgecolor="black", markeredgewidth=0.6,
                label=label or None, zorder=5)
        labelled += 1 if label else 0
    if node.boolean("logy"):
        ax.set_yscale("log")
    if node.string("aspect", "auto", choices=("auto", "equal")) == "equal":
        ax.set_aspect("equal", adjustable="datalim")
    ax.set_ylabel(node.string("ylabel", ""))
    ax.grid(True, which="major")
    ax.set_axisbelow(True)
    ax.tick_params(direction="out", length=3)
    if labelled > 1:
        outside = node.string("legend", "best", choices=("best", "outside")) == "outside"
        if outside or labelled > LEGEND_INSIDE_MAX:
            # beside the axes, so it hides no data (the tight bounding box keeps it); many
            # entries inside would cover the curves
            ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
        else:
            ax.legend(loc="best")


def figure_curves(fig_node, title):
    panels = fig_node.objects("panels")
    if not panels:
        fig_node.fail("must hold at least one panel", "panels")
    n = len(panels)
    fig, axes = plt.subplots(n, 1, figsize=(5.5, 1.9 * n + 0.5), sharex=True, squeeze=False)
    for ax, panel in zip(axes[:, 0], panels):
        draw_panel(ax, panel)
    axes[-1, 0].set_xlabel(fig_node.string("xlabel", ""))
    if title:
        axes[0, 0].set_title(title)
    fig.align_ylabels(axes[:, 0])
    fig.tight_layout(h_pad=0.6)
    return fig


# ---------------------------------------------------------------------------

FIGURE_KINDS = {"poses": figure_poses, "curves": figure_curves}


def save(fig, out_dir, fig_id, title, doc_meta):
    paths = []
    png = os.path.join(out_dir, f"{fig_id}.png")
    fig.savefig(png, dpi=PNG_DPI, metadata={"Software": None})
    paths.append(png)
    pdf = os.path.join(out_dir, f"{fig_id}.pdf")
    # no CreationDate: identical input gives an identical PDF
    meta = {"CreationDate": None, "Creator": "sinew plot_figures.py", "Title": title or fig_id}
    meta.update(doc_meta)
    fig.savefig(pdf, metadata=meta)
    paths.append(pdf)
    plt.close(fig)
    return paths


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except OSError as e:
        raise InputError(f"cannot read: {e.strerror}") from None
    except json.JSONDecodeError as e:
        raise InputError(f"line {e.lineno} column {e.colno}: invalid JSON: {e.msg}") from None
    if not isinstance(doc, dict):
        raise InputError("top level must be an object with a 'figures' list")
    if "figures" not in doc:
        raise InputError("missing key 'figures'")
    if not isinstance(doc["figures"], list):
        raise InputError("'figures' must be a list")
    return doc


def check_ids(figures):
    """Ids become file names: they must exist, be unique and be plain."""
    seen = set()
    for i, fig in enumerate(figures):
        if not isinstance(fig, dict):
            raise InputError(f"figure #{i}: expected an object")
        if "id" not in fig:
            raise InputError(f"figure #{i}: missing key 'id'")
        fig_id = fig["id"]
        if (not isinstance(fig_id, str) or not fig_id
                or not all(c.isalnum() or c in "_-." for c in fig_id) or fig_id[0] == "."):
            raise InputError(f"figure #{i}: id {fig_id!r} must be a non-empty name of "
                             "letters, digits, '_', '-', '.'")
        if fig_id in seen:
            raise InputError(f"figure '{fig_id}': duplicate id")
        seen.add(fig_id)


def main(argv):
    if len(argv) != 3:
        print(f"usage: {argv[0]} FIGURES_JSON OUT_DIR", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        doc = load(argv[1])
        figures = doc["figures"]
        check_ids(figures)
        # the paper and its citation travel in the PDF's Keywords and Subject fields
        doc_meta = {pdf_key: doc[key] for key, pdf_key in (("paper", "Keywords"),
                                                           ("source", "Subject"))
                    if isinstance(doc.get(key), str)}
        configure_matplotlib()
        # draw everything before saving anything, so a bad input writes no files
        drawn = []
        for raw in figures:
            node = Node(raw, raw["id"], "")
            kind = node.string("kind", required=True, choices=tuple(FIGURE_KINDS))
            title = node.string("title", "")
            node.string("caption")  # checked, not drawn: the caption belongs to the text
            drawn.append((FIGURE_KINDS[kind](node, title), raw["id"], title))
        os.makedirs(argv[2], exist_ok=True)
        for fig, fig_id, title in drawn:
            for path in save(fig, argv[2], fig_id, title, doc_meta):
                print(f"wrote {path}", file=sys.stderr)
    except InputError as e:
        print(f"plot_figures: {argv[1]}: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
