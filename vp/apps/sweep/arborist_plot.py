#!/usr/bin/env python3
"""arborist-vp plot: draw a sweep store's results (docs/explore.md).

    arborist-vp plot STORE [--out DIR] [--x AXIS] [--y METRIC]

STORE is a result store of `arborist-vp sweep` (or `arborist-vp explore`): DIR/results.jsonl.
Its axes are the options, parameters and presets whose values differ between its points. Drawn,
each as PNG and SVG in --out (default STORE/plots):

- axis-AXIS: METRIC against each axis (a line over numbers, bars over names), one series per
  combination of the other axes (seeds averaged, their range as error bars);
- pareto-latency-area, pareto-latency-energy: latency against area and against energy per
  query, one panel per workload, the non-dominated configurations marked and joined;
- ablation: when an axis is the preset, METRIC and the speedup over the first preset, per
  workload.

The images are deterministic: a fixed style and size, no date in the SVG, a fixed SVG hash salt.
Exit codes: 0 drawn, 2 bad input (no store, an empty store, an unknown metric or axis).
"""
import argparse
import importlib
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import arborist_sweep as sweep  # noqa: E402

EXIT_OK, EXIT_BAD_INPUT = 0, 2
DEBIAN_PYTHON = "/usr/bin/python3"
WIDTH, HEIGHT, DPI = 8.0, 5.0, 100  # every figure: 800 x 500 pixels
SVG_SALT = "arborist-vp"
PROG = "arborist-vp plot"


class PlotError(Exception):
    """Bad input: the message names it."""


def die(msg, code=EXIT_BAD_INPUT, prog=PROG):
    sys.stderr.write("%s: error: %s\n" % (prog, msg))
    sys.exit(code)


def need_module(name, package, prog=PROG):
    """Imports a module of a Debian package; without it in this interpreter, re-executes the tool
    once with Debian's python3 (where apt-get installs it), else fails naming the package."""
    try:
        return importlib.import_module(name)
    except ImportError:
        pass
    mine = os.path.realpath(sys.executable or "")
    if (os.environ.get("ARBORIST_TOOL_REEXEC") != "1" and os.access(DEBIAN_PYTHON, os.X_OK)
            and os.path.realpath(DEBIAN_PYTHON) != mine):
        os.environ["ARBORIST_TOOL_REEXEC"] = "1"
        os.execv(DEBIAN_PYTHON, [DEBIAN_PYTHON, os.path.abspath(sys.argv[0])] + sys.argv[1:])
    die("%s (%s) has no module '%s': install Debian's %s (scripts/lib/common.sh lists it) or set ARBORIST_PYTHON "
        "to a python3 that has it" % (sys.executable, sys.version.split()[0], name, package), 3, prog)


def matplotlib_agg(prog=PROG):
    """pyplot, headless, with the fixed style."""
    mpl = need_module("matplotlib", "python3-matplotlib", prog)
    mpl.use("Agg")
    mpl.rcdefaults()  # no matplotlibrc of the user's
    mpl.rcParams.update({"svg.hashsalt": SVG_SALT, "svg.fonttype": "path", "figure.dpi": DPI,
                         "savefig.dpi": DPI, "font.family": "DejaVu Sans", "axes.grid": True,
                         "grid.alpha": 0.3, "axes.prop_cycle": mpl.cycler(color=[
                             "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
                             "#7f7f7f", "#bcbd22", "#17becf"])})
    import matplotlib.pyplot as plt
    return plt


# ---- the store --------------------------------------------------------------------------------

def load_store(path):
    """The store's last record per key, ordered by grid index; raises PlotError when it has none."""
    jl = os.path.join(path, sweep.STORE)
    if not os.path.isdir(path):
        raise PlotError("store %s: no such directory" % path)
    if not os.path.isfile(jl):
        raise PlotError("store %s: no %s in it (not a store of arborist-vp sweep)" % (path, sweep.STORE))
    recs = {}
    with open(jl, "rb") as f:
        for line in f:
            try:
                r = json.loads(line)
                recs[r["key"]] = r
            except (ValueError, KeyError, TypeError):
                continue  # a torn line
    if not recs:
        raise PlotError("store %s: empty (no point stored in %s)" % (path, sweep.STORE))
    out = sorted(recs.values(), key=lambda r: (r.get("index", 0), r["key"]))
    ok = [r for r in out if r["status"] == "ok" and r.get("result")]
    if not ok:
        raise PlotError("store %s: none of its %d points succeeded (nothing to draw)" % (path, len(out)))
    return ok, len(out) - len(ok)


def point_values(rec):
    """{name: value text} of a record's configuration: options, parameters and the preset list."""
    p = rec["point"]
    v = dict(p["options"])
    v.update(p["params"])
    v["preset"] = ",".join(p["presets"])
    return v


def store_axes(recs):
    """The names whose values differ between the points, options first (sweep's order)."""
    names = {}
    for r in recs:
        for k, v in point_values(r).items():
            names.setdefault(k, set()).add(v)
    for r in recs:  # a name some points lack
        pv = point_values(r)
        for k in names:
            if k not in pv:
                names[k].add("")
    varying = [k for k, vs in names.items() if len(vs) > 1]
    order = sweep.OPTION_ORDER
    return sorted(varying, key=lambda k: (0 if k in order else 1 if "." not in k else 2,
                                          order.index(k) if k in order else 0, k))


def metric_names(rec):
    """The numeric metrics of a record's result: top-level figures, energy.*, counters.*."""
    res = rec["result"]
    out = [k for k, v in res.items() if isinstance(v, (int, float)) and not isinstance(v, bool)
           and k not in ("schema_version", "firmware_exit_code", "samples")]
    for k, v in (res.get("energy") or {}).items():
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            out.append(k)
    out += ["counters." + k for k, v in (res.get("counters") or {}).items() if isinstance(v, (int, float))]
    return out


def metric(rec, name):
    """A metric of a record: a result member, an energy member (NAME or energy.NAME), counters.NAME."""
    res = rec["result"]
    if name.startswith("counters."):
        v = (res.get("counters") or {}).get(name[len("counters."):])
    elif name.startswith("energy."):
        v = (res.get("energy") or {}).get(name[len("energy."):])
    elif name in res:
        v = res[name]
    else:
        v = (res.get("energy") or {}).get(name)
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return None
    return float(v)


def check_metric(recs, name):
    if all(metric(r, name) is None for r in recs):
        names = sorted(set(n for n in metric_names(recs[0]) if not n.startswith("counters.")))
        raise PlotError("--y %s: unknown metric (no point has it); metrics: %s, energy.NAME, counters.NAME" % (
            name, ", ".join(names)))


def as_number(text):
    try:
        x = float(text)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def sort_values(values):
    """Axis values in order: by number when every one is a number, else as first seen."""
    if all(as_number(v) is not None for v in values):
        return sorted(values, key=as_number), True
    return list(values), False


def unique(seq):
    out = []
    for s in seq:
        if s not in out:
            out.append(s)
    return out


def label_of(names, values):
    return ", ".join("%s=%s" % (n, v) for n, v in zip(names, values)) or "all points"


def short(name):
    return name.split(".")[-1] if "." in name else name


# ---- Pareto -----------------------------------------------------------------------------------

def dominates(a, b):
    """a dominates b (both minimised): no worse in every objective, better in one."""
    return all(x <= y for x, y in zip(a, b)) and any(x < y for x, y in zip(a, b))


def pareto_front(points):
    """The indices of the non-dominated points of [objective tuples]."""
    return [i for i, p in enumerate(points) if not any(dominates(q, p) for j, q in enumerate(points) if j != i)]


def configurations(recs, axes, ys):
    """[(workload, config label, [mean of y per ys])]: points of one configuration (seeds) averaged."""
    others = [a for a in axes if a not in ("seed", "workload")]
    groups = {}
    for r in recs:
        pv = point_values(r)
        key = (pv.get("workload", ""), tuple(pv.get(a, "") for a in others))
        vals = [metric(r, y) for y in ys]
        if any(v is None for v in vals):
            continue
        groups.setdefault(key, []).append(vals)
    out = []
    for (wl, cfg), rows in groups.items():
        out.append((wl, label_of(others, cfg), [sum(c) / len(c) for c in zip(*rows)]))
    return out


# ---- the figures ------------------------------------------------------------------------------

def save(plt, fig, out_dir, stem, written):
    for ext in ("png", "svg"):
        path = os.path.join(out_dir, "%s.%s" % (stem, ext))
        tmp = os.path.join(out_dir, ".%s.tmp.%s" % (stem, ext))
        meta = {"Date": None} if ext == "svg" else {"Software": None}
        fig.savefig(tmp, format=ext, metadata=meta)
        os.replace(tmp, path)
        written.append(path)
    plt.close(fig)


def safe_name(name):
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in name)


def plot_axis(plt, recs, axes, x, y, out_dir, written):
    """y against axis x: a series per combination of the other axes (seeds averaged)."""
    others = [a for a in axes if a != x and not (a == "seed" and x != "seed")]
    xs, numeric = sort_values(unique(point_values(r).get(x, "") for r in recs))
    series = {}
    for r in recs:
        pv = point_values(r)
        v = metric(r, y)
        if v is None:
            continue
        s = series.setdefault(tuple(pv.get(a, "") for a in others), {})
        s.setdefault(pv.get(x, ""), []).append(v)
    fig, ax = plt.subplots(figsize=(WIDTH, HEIGHT))
    names = list(series)
    if numeric:
        for s in names:
            pts = [(as_number(k), vs) for k, vs in series[s].items()]
            pts.sort()
            mean = [sum(vs) / len(vs) for _, vs in pts]
            lo = [m - min(vs) for m, (_, vs) in zip(mean, pts)]
            hi = [max(vs) - m for m, (_, vs) in zip(mean, pts)]
            ax.errorbar([p for p, _ in pts], mean, yerr=[lo, hi] if any(lo + hi) else None, marker="o", capsize=3,
                        label=label_of(others, s))
        if len(xs) > 2 and all(as_number(v) > 0 for v in xs) and as_number(xs[-1]) / as_number(xs[0]) >= 16:
            ax.set_xscale("log", base=2)
        ax.set_xticks([as_number(v) for v in xs])
        ax.set_xticklabels(xs)
        ax.minorticks_off()
    else:
        width = 0.8 / max(1, len(names))
        for i, s in enumerate(names):
            pos = [j + (i - (len(names) - 1) / 2) * width for j, v in enumerate(xs) if v in series[s]]
            mean = [sum(series[s][v]) / len(series[s][v]) for v in xs if v in series[s]]
            ax.bar(pos, mean, width=width, label=label_of(others, s))
        ax.set_xticks(range(len(xs)))
        ax.set_xticklabels([v or "(none)" for v in xs], rotation=15 if max(len(v) for v in xs) > 12 else 0,
                           fontsize=8)
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    ax.set_title("%s against %s" % (y, x))
    if len(names) > 1 or others:
        ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    save(plt, fig, out_dir, "axis-" + safe_name(x), written)


def front_panel(ax, pts, xlabel, ylabel, title, ref=None):
    """A scatter of (x, y) points, both minimised, the non-dominated ones marked and joined; ref a star."""
    front = pareto_front(pts)
    rest = [i for i in range(len(pts)) if i not in front]
    ax.scatter([pts[i][0] for i in rest], [pts[i][1] for i in rest], color="#9e9e9e", s=18,
               label="dominated (%d)" % len(rest))
    fp = sorted(pts[i] for i in front)
    ax.plot([p[0] for p in fp], [p[1] for p in fp], color="#d62728", marker="o", drawstyle="steps-post",
            label="Pareto front (%d)" % len(fp))
    if ref is not None:
        ax.scatter([ref[0]], [ref[1]], color="black", marker="*", s=120, zorder=3, label="reference")
    ax.set_title(title, fontsize=10)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=7, loc="best")


def plot_pareto(plt, recs, axes, cost, cost_label, out_dir, stem, written):
    """latency_ms against a cost, a panel per workload, the non-dominated configurations marked."""
    cfgs = configurations(recs, axes, ["latency_ms", cost])
    workloads = unique(w for w, _, _ in cfgs)
    fig, axs = plt.subplots(1, len(workloads), figsize=(WIDTH, HEIGHT), squeeze=False)
    for ax, wl in zip(axs[0], workloads):
        front_panel(ax, [tuple(v) for w, _, v in cfgs if w == wl], "latency_ms", cost_label, wl or "all points")
    fig.suptitle("Pareto front: latency against %s" % cost_label, fontsize=11)
    fig.tight_layout()
    save(plt, fig, out_dir, stem, written)


def plot_study(objectives, values, ref, out_dir, prog=PROG):
    """A search's trials (explore): the first objective against each other one, fronts marked, the
    reference a star; one objective: its value per trial and the best so far. Returns the files."""
    os.makedirs(out_dir, exist_ok=True)
    plt = matplotlib_agg(prog)
    written = []
    others = objectives[1:]
    fig, axs = plt.subplots(1, max(1, len(others)), figsize=(WIDTH, HEIGHT), squeeze=False)
    if others:
        for ax, (k, o) in zip(axs[0], enumerate(others, 1)):
            front_panel(ax, [(v[0], v[k]) for v in values], objectives[0], o, "%s against %s" % (objectives[0], o),
                        (ref[0], ref[k]) if ref else None)
    else:
        ax = axs[0][0]
        ys = [v[0] for v in values]
        ax.plot(range(len(ys)), ys, marker="o", linestyle="none", color="#9e9e9e", label="trial")
        ax.plot(range(len(ys)), [min(ys[:i + 1]) for i in range(len(ys))], color="#d62728", label="best so far")
        if ref:
            ax.axhline(ref[0], color="black", linewidth=0.8, label="reference")
        ax.set_xlabel("trial")
        ax.set_ylabel(objectives[0])
        ax.legend(fontsize=7, loc="best")
    fig.suptitle("Design-space search: %d trials" % len(values), fontsize=11)
    fig.tight_layout()
    save(plt, fig, out_dir, "front", written)
    return written


def plot_ablation(plt, recs, axes, y, out_dir, written):
    """y and the speedup over the first preset, per preset, bars grouped by workload (seeds averaged)."""
    presets = unique(point_values(r)["preset"] for r in recs)
    workloads = unique(point_values(r).get("workload", "") for r in recs)
    vals = {}
    for r in recs:
        pv = point_values(r)
        v = metric(r, y)
        if v is not None:
            vals.setdefault((pv.get("workload", ""), pv["preset"]), []).append(v)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(WIDTH, HEIGHT))
    width = 0.8 / len(presets)
    for i, p in enumerate(presets):
        pos, mean, speed = [], [], []
        for j, w in enumerate(workloads):
            if (w, p) not in vals:
                continue
            m = sum(vals[(w, p)]) / len(vals[(w, p)])
            base = vals.get((w, presets[0]))
            pos.append(j + (i - (len(presets) - 1) / 2) * width)
            mean.append(m)
            speed.append((sum(base) / len(base)) / m if base and m else 0.0)
        a1.bar(pos, mean, width=width, label=p or "(no preset)")
        a2.bar(pos, speed, width=width, label=p or "(no preset)")
    for ax, title in ((a1, y), (a2, "speedup over %s (%s)" % (presets[0] or "no preset", y))):
        ax.set_xticks(range(len(workloads)))
        ax.set_xticklabels([w or "all" for w in workloads], fontsize=8)
        ax.set_title(title, fontsize=9)
    a2.axhline(1.0, color="black", linewidth=0.8)
    a1.legend(fontsize=7, loc="best")
    fig.suptitle("Ablation over the presets", fontsize=11)
    fig.tight_layout()
    save(plt, fig, out_dir, "ablation", written)


def plot_store(store, out_dir=None, x=None, y="latency_ms", which=("axes", "pareto", "ablation"), prog=PROG):
    """Draws the figures of a store; returns the files written. Raises PlotError on bad input."""
    recs, failed = load_store(store)
    check_metric(recs, y)
    axes = store_axes(recs)
    if x is not None and x not in axes:
        raise PlotError("--x %s: not an axis of store %s (its axes: %s)" % (
            x, store, ", ".join(axes) if axes else "none: every point has the same configuration"))
    out_dir = out_dir or os.path.join(store, "plots")
    os.makedirs(out_dir, exist_ok=True)
    plt = matplotlib_agg(prog)
    written = []
    if "axes" in which:
        for a in ([x] if x else axes):
            plot_axis(plt, recs, axes, a, y, out_dir, written)
    if "pareto" in which:
        for cost, stem in (("area_mm2", "pareto-latency-area"), ("energy_per_query_uj", "pareto-latency-energy")):
            if any(metric(r, cost) is not None for r in recs):
                plot_pareto(plt, recs, axes, cost, cost, out_dir, stem, written)
    if "ablation" in which and "preset" in axes:
        plot_ablation(plt, recs, axes, y, out_dir, written)
    return written, len(recs), failed


def main(argv):
    ap = argparse.ArgumentParser(
        prog=PROG, description="Draws a sweep store's results as PNG and SVG: a chart per axis, Pareto fronts of "
                               "latency against area and energy, the ablation over presets. See docs/explore.md.",
        epilog="exit codes: 0 drawn, 2 bad input (no store, an empty store, an unknown metric or axis)")
    ap.add_argument("store", metavar="STORE", help="a result store of arborist-vp sweep (DIR with results.jsonl)")
    ap.add_argument("--out", metavar="DIR", help="where the images go (default STORE/plots)")
    ap.add_argument("--x", metavar="AXIS", help="draw only this axis (default every axis of the store)")
    ap.add_argument("--y", metavar="METRIC", default="latency_ms",
                    help="the metric: a result figure (latency_ms, cycles, path_cost), an energy member "
                         "(energy_per_query_uj, area_mm2, ...) or counters.NAME (default latency_ms)")
    a = ap.parse_args(argv)
    try:
        written, n, failed = plot_store(a.store, a.out, a.x, a.y)
    except PlotError as e:
        die(str(e))
    for w in written:
        print(w)
    sys.stderr.write("%s: %d points drawn%s, %d files in %s\n" % (
        PROG, n, " (%d failed points left out)" % failed if failed else "", len(written),
        os.path.dirname(written[0]) if written else "-"))
    return EXIT_OK


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
