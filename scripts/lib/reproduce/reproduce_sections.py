"""The sections of scripts/reproduce: their points, their rows, their tables and figures."""
import csv
import io
import json
import os
import shutil

import arborist_sweep as sweep
from reproduce import (ACCEL, DEV_ACCEL, GOLDEN_PLANNERS, TOOLBOX, WORKLOADS, Chip, Golden, Rows, band_text,
                       cpu_ms, fmt, geomean, golden_args, mean, paper_text, problem, res, resolve_n, say)

NOT_LPE = "not available: the VP has no Look-ahead Planning Engine flags (DEV run)"
NOT_HQD = "not available: the VP has no HQD flags (DEV run)"


def lat(chip, keys):
    """The mean latency (ms) of the points keys (the seeds of one configuration); None if one failed."""
    vals = [res(chip.rec(k), "latency_ms") for k in keys]
    return None if not vals or any(v is None for v in vals) else mean(vals)


def ratio(a, b):
    return a / b if a is not None and b else None


def first_error(chip, keys):
    for k in keys:
        e = chip.error(k)
        if e:
            return "point failed: %s" % e
    return None


class Section:
    title = ""
    needs = None  # "lpe" or "hqd": left out of a DEV run

    def __init__(self, ctx):
        self.ctx, self.cfg = ctx, ctx.cfg
        self.chip = Chip(ctx, self.name)
        self.checks = []  # (chip key, golden key)
        self.available = not (ctx.dev and self.needs)
        if self.available:
            self.build()

    def add(self, options, preset, params=None, check=True):
        k = self.chip.add(options, preset, params)
        planner = options.get("planner", "fmt")
        if check and planner in GOLDEN_PLANNERS:
            opts = {n: str(v) for n, v in options.items() if v is not None}
            self.checks.append((k, self.ctx.golden_check.add(golden_args(opts))))
        return k

    def seeds_of(self, make):
        return [make(s) for s in self.cfg["seeds"]]

    def figure(self, stem, workload, x, title_note=""):
        """Draws latency against x for one workload's points of this section (arborist-vp plot)."""
        import arborist_plot as plot
        recs = [r for r in self.chip.records.values()
                if r["status"] == "ok" and r["point"]["options"].get("workload") == workload]
        if not recs:
            return None
        tmp = os.path.join(self.ctx.out, "stores", "figure-data", stem)
        shutil.rmtree(tmp, ignore_errors=True)
        os.makedirs(tmp)
        with open(os.path.join(tmp, sweep.STORE), "w") as f:
            for r in sorted(recs, key=lambda r: (r.get("index", 0), r["key"])):
                f.write(json.dumps(r, sort_keys=True) + "\n")
        return draw(plot, tmp, stem, self.ctx, x=x, which=("axes",))


def draw(plot, store, stem, ctx, x=None, which=("axes",)):
    out = os.path.join(ctx.out, "stores", "figure-data", stem + ".out")
    shutil.rmtree(out, ignore_errors=True)
    try:
        written, _, _ = plot.plot_store(store, out, x=x, which=which)
    except plot.PlotError as e:
        say("figure %s: %s" % (stem, e))
        return None
    names = []
    for w in written:
        ext = w.rsplit(".", 1)[1]
        dst = os.path.join(ctx.out, "figures", "%s.%s" % (stem, ext))
        shutil.move(w, dst)
        names.append(dst)
    shutil.rmtree(out, ignore_errors=True)
    return "figures/%s" % stem if names else None


def embed(fig, caption):
    if not fig:
        return ["", "(no figure: no successful point)", ""]
    return ["", "![%s](%s.svg)" % (caption, fig), "", "[PNG](%s.png) | [SVG](%s.svg)" % (fig, fig), ""]


# ---- Table III and the ablation ----------------------------------------------------------------

class Main(Section):
    name = "main"
    title = "Table III and the ablation"
    STEPS = [("tigris", "asic-tigris", "fmt"), ("pqr", "asic-tigris+pqr", "fmt"), ("toolbox", TOOLBOX, "arborist"),
             ("accel", None, "arborist")]

    def build(self):
        ctx = self.ctx
        self.k = {}
        for wl in self.cfg["main"]:
            n = resolve_n(ctx, wl, self.cfg["n"][wl])
            for step, preset, planner in self.STEPS:
                self.k[(wl, step)] = self.seeds_of(lambda s: self.add(
                    dict(problem(ctx, wl, n, s), planner=planner, split="histogram"), preset or ctx.accel))
            self.n = getattr(self, "n", {})
            self.n[wl] = n
        # The golden Arborist timed on this machine (float64, the CPU baseline), threads 1/2/4.
        self.t = {}
        for wl in self.cfg["main"]:
            for th in self.cfg["threads"]:
                self.t[(wl, th)] = [ctx.golden_timed.add(golden_args(
                    {k: str(v) for k, v in dict(problem(ctx, wl, self.n[wl], s), planner="arborist",
                                                split="histogram").items()}, th, "float64"), r)
                    for s in self.cfg["seeds"] for r in range(self.cfg["repeats"])]

    def analyse(self, rows):
        ctx, out = self.ctx, []
        wls = self.cfg["main"]
        t3 = ["| workload | N | chip asic-tigris ms | paper | chip %s ms | paper (Ours) | chip speedup | paper "
              "speedup | golden 1T ms | 2T | 4T | paper CPU 1T | 2T | 4T | 24T | paper GPU GMT* | paper MOPED |"
              % ACCEL,
              "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
        speed = {}
        for wl in wls:
            n = self.n[wl]
            nnote = "" if n == ctx.workloads[wl]["N"] else "N = %d (paper N = %d)" % (n, ctx.workloads[wl]["N"])
            ms = {step: lat(self.chip, self.k[(wl, step)]) for step, _, _ in self.STEPS}
            err = {step: first_error(self.chip, self.k[(wl, step)]) for step, _, _ in self.STEPS}
            cpu = {}
            for th in self.cfg["threads"]:
                v = [cpu_ms(ctx.golden_timed.rec(k)) for k in self.t[(wl, th)]]
                cpu[th] = None if any(x is None for x in v) else sorted(v)[len(v) // 2]
            nd = bool(nnote)
            rows.put("t3.tigris." + wl, ms["tigris"], nnote, missing=err["tigris"], n_differs=nd)
            rows.put("t3.accel." + wl, ms["accel"], nnote, uses_accel=True, missing=err["accel"], n_differs=nd)
            for th in (1, 2, 4):
                rows.put("t3.cpu%d.%s" % (th, wl), cpu.get(th),
                         "; ".join(x for x in [nnote, "wall clock of this machine (median of %d)" %
                                               self.cfg["repeats"]] if x),
                         missing=None if th in cpu else "threads %d not run in this mode" % th, n_differs=nd,
                         wall=True)
            for th in (24,):
                rows.put("t3.cpu%d.%s" % (th, wl), None)
            for o in ("gpu", "moped"):
                rows.put("t3.%s.%s" % (o, wl), None)
            for step in ("pqr", "toolbox", "accel"):
                speed[(wl, step)] = ratio(ms["tigris"], ms[step])
            p = lambda rid: ctx.paper[rid]["value"]  # noqa: E731
            t3.append("| %s | %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                wl, n, fmt(ms["tigris"]), fmt(p("t3.tigris." + wl)), fmt(ms["accel"]), fmt(p("t3.accel." + wl)),
                fmt(speed[(wl, "accel")], 3), fmt(p("t3.tigris." + wl) / p("t3.accel." + wl), 3),
                fmt(cpu.get(1)), fmt(cpu.get(2)), fmt(cpu.get(4)), fmt(p("t3.cpu1." + wl)), fmt(p("t3.cpu2." + wl)),
                fmt(p("t3.cpu4." + wl)), fmt(p("t3.cpu24." + wl)), fmt(p("t3.gpu." + wl)), fmt(p("t3.moped." + wl))))
        out += ["## Table III: latency", "",
                "Chip latency at 500 MHz (simulated cycles / 500e3, the mean over the seeds); the golden Arborist "
                "(`arborist plan --planner arborist --split histogram`, float64) timed on this machine with 1/2/4 "
                "threads: KD-tree build plus search, wall clock, the median of the repeats, beside the paper's CPU "
                "columns (an AMD Threadripper 3960X). The paper's GPU and MOPED columns are context only.", ""] + t3
        # The ablation.
        for wl in wls:
            nnote = "" if self.n[wl] == ctx.workloads[wl]["N"] else "N = %d (paper N = %d)" % (
                self.n[wl], ctx.workloads[wl]["N"])
            rows.put("abl.pqr." + wl, speed[(wl, "pqr")], nnote)
            rows.put("abl.accel." + wl, speed[(wl, "accel")], nnote, uses_accel=True)
            if wl in ("5d-arm", "7d-arm"):
                rows.put("abl.toolbox." + wl, speed[(wl, "toolbox")], nnote)
        low = [w for w in wls if w in ("2d-city", "2d-maze", "3d-drone")]
        tb = [speed[(w, "toolbox")] for w in low]
        rows.put("abl.toolbox.max-2d3d", max(tb) if tb and None not in tb else None,
                 "the largest of %s" % ", ".join(low))
        acc = [speed[(w, "accel")] for w in wls]
        rows.put("abl.accel.geomean", geomean(acc) if None not in acc and len(wls) == 5 else None,
                 "over %s" % ", ".join(wls), uses_accel=True,
                 missing=None if len(wls) == 5 else "this mode runs %d of the 5 workloads" % len(wls))
        out += ["", "## Ablation: asic-tigris -> +pqr -> +toolbox -> %s" % ACCEL, "",
                "Speedup over asic-tigris (FMT*) of each step: +pqr (FMT*), +toolbox (Arborist, the Split Detector's "
                "histogram), %s (Arborist, every block on). Paper: PQR 1.2-2.4x, +Toolbox up to 6.3x and 1.4-1.6x "
                "on 5D/7D, the full design 15.0x / 14.9x / 14.1x / 3.9-4.2x, 8.8x geomean." % ACCEL, "",
                "| workload | +pqr | +toolbox | %s | average active trees (%s) |" % (ACCEL, ACCEL),
                "|---|---:|---:|---:|---:|"]
        for wl in wls:
            recs = [self.chip.rec(k) for k in self.k[(wl, "accel")]]
            act = mean([ratio(res(r, "counters", "accel.manager.active_trees_sum"),
                              res(r, "counters", "accel.manager.rounds")) for r in recs])
            out.append("| %s | %s | %s | %s | %s |" % (wl, fmt(speed[(wl, "pqr")], 3), fmt(speed[(wl, "toolbox")], 3),
                                                       fmt(speed[(wl, "accel")], 3), fmt(act, 3)))
        import arborist_plot as plot
        fig = draw(plot, self.chip_store(), "ablation", ctx, which=("ablation",))
        out += embed(fig, "ablation")
        # Path quality: Arborist's cost against FMT*'s on the same samples (the chip's).
        for wl in wls:
            c = [ratio(res(self.chip.rec(a), "path_cost"), res(self.chip.rec(f), "path_cost"))
                 for a, f in zip(self.k[(wl, "accel")], self.k[(wl, "tigris")])]
            rows.put("q.arborist." + wl, None if None in c else max(c, key=lambda x: abs(x - 1)),
                     "chip: Arborist (%s) cost / FMT* (asic-tigris) cost, the seed farthest from 1" % ACCEL,
                     uses_accel=True)
        return out

    def chip_store(self):
        return os.path.join(self.ctx.out, "stores", self.name)


# ---- look-ahead --------------------------------------------------------------------------------

class Lookahead(Section):
    name = "lookahead"
    needs = "lpe"

    def build(self):
        ctx = self.ctx
        self.k = {}
        for wl in self.cfg["sweep"]:
            n = resolve_n(ctx, wl, self.cfg["sweep_n"][wl])
            for L in self.cfg["lookahead"]:
                for d in ("on", "off"):
                    self.k[(wl, L, d)] = self.seeds_of(lambda s: self.add(
                        dict(problem(ctx, wl, n, s), planner="arborist", split="histogram", lookahead=L, discard=d),
                        ctx.accel))

    def analyse(self, rows):
        out = ["## Look-ahead depth L, with and without discard", ""]
        if not self.available:
            for wl in WORKLOADS:
                rows.put("la.l1." + wl, None, missing=NOT_LPE)
                rows.put("la.discard." + wl, None, missing=NOT_LPE)
            return out + [NOT_LPE + ".", ""]
        Ls = self.cfg["lookahead"]
        out += ["Speedup over L = 0 (the LPE off, discard on) of Arborist on %s; paper: L = 1 about 2x, discard "
                "consistently faster." % ACCEL, "",
                "| workload | discard | " + " | ".join("L=%d" % L for L in Ls) + " |",
                "|---|---|" + "---:|" * len(Ls)]
        for wl in self.cfg["sweep"]:
            base = lat(self.chip, self.k[(wl, 0, "on")]) if 0 in Ls else None
            sp = {}
            for d in ("on", "off"):
                for L in Ls:
                    sp[(L, d)] = ratio(base, lat(self.chip, self.k[(wl, L, d)]))
                out.append("| %s | %s | %s |" % (wl, d, " | ".join(fmt(sp[(L, d)], 3) for L in Ls)))
            rows.put("la.l1." + wl, sp.get((1, "on")), missing=first_error(self.chip, self.k.get((wl, 1, "on"), [])))
            r = [ratio(sp[(L, "on")], sp[(L, "off")]) for L in Ls if L > 0]
            rows.put("la.discard." + wl, None if None in r or not r else min(r), "min over L of on / off")
        for wl in self.cfg["sweep"]:
            out += embed(self.figure("lookahead-" + wl, wl, "lookahead"), "latency against L, " + wl)
        return out


# ---- MAX_TREE ----------------------------------------------------------------------------------

class MaxTree(Section):
    name = "maxtree"

    def build(self):
        ctx = self.ctx
        self.k = {}
        for wl in self.cfg["maxtree"]:
            n = resolve_n(ctx, wl, self.cfg["sweep_n"].get(wl, self.cfg["n"].get(wl, "paper")))
            for m in self.cfg["max_trees"]:
                self.k[(wl, m)] = self.seeds_of(lambda s: self.add(
                    dict(problem(ctx, wl, n, s), planner="arborist", split="histogram", **{"max-trees": m}), TOOLBOX))

    def analyse(self, rows):
        ms = self.cfg["max_trees"]
        out = ["## MAX_TREE", "",
               "Arborist on %s (inter-tree parallelism alone, as the paper's Fig. (a)) against MAX_TREE; speedup over "
               "MAX_TREE = 1. Saturation: the smallest MAX_TREE within 5 %% of the best latency (paper: 6-8)."
               % TOOLBOX, "", "| workload | " + " | ".join("%d" % m for m in ms) + " | saturation |",
               "|---|" + "---:|" * (len(ms) + 1)]
        for wl in self.cfg["maxtree"]:
            L = {m: lat(self.chip, self.k[(wl, m)]) for m in ms}
            sat = None
            if None not in L.values():
                best = min(L.values())
                sat = min(m for m in ms if L[m] <= best * 1.05)
            rows.put("mt.saturation." + wl, sat, "MAX_TREE values run: %s" % ",".join(map(str, ms)))
            out.append("| %s | %s | %s |" % (wl, " | ".join(fmt(ratio(L[ms[0]], L[m]), 3) for m in ms), fmt(sat)))
        for wl in self.cfg["maxtree"]:
            out += embed(self.figure("maxtree-" + wl, wl, "max-trees"), "latency against MAX_TREE, " + wl)
        return out


# ---- TTUs --------------------------------------------------------------------------------------

class Ttu(Section):
    name = "ttu"

    def build(self):
        ctx = self.ctx
        self.k = {}
        for wl in self.cfg["sweep"]:
            n = resolve_n(ctx, wl, self.cfg["sweep_n"][wl])
            for t in self.cfg["ttus"]:
                self.k[(wl, t)] = self.seeds_of(lambda s: self.add(
                    dict(problem(ctx, wl, n, s), planner="arborist", split="histogram"), ctx.accel,
                    {"accel.kd.search.top_tree_units": t}))

    def analyse(self, rows):
        ts = self.cfg["ttus"]
        out = ["## Top-Tree Units", "",
               "Arborist on %s (look-ahead at the workload's L) against accel.kd.search.top_tree_units; speedup "
               "over %d TTUs. Paper: 64 -> 128 gives 2.1-30.9 %% more." % (ACCEL, ts[0]), "",
               "| workload | " + " | ".join("%d" % t for t in ts) + " | 64 -> 128 gain % |",
               "|---|" + "---:|" * (len(ts) + 1)]
        for wl in self.cfg["sweep"]:
            L = {t: lat(self.chip, self.k[(wl, t)]) for t in ts}
            g = ratio(L.get(64), L.get(128))
            gain = (g - 1) * 100 if g is not None else None
            rows.put("ttu.gain." + wl, gain, uses_accel=True)
            out.append("| %s | %s | %s |" % (wl, " | ".join(fmt(ratio(L[ts[0]], L[t]), 3) for t in ts), fmt(gain, 3)))
        for wl in WORKLOADS:
            if wl not in self.cfg["sweep"]:
                rows.put("ttu.gain." + wl, None, missing="not run in this mode")
        for wl in self.cfg["sweep"]:
            out += embed(self.figure("ttu-" + wl, wl, "accel.kd.search.top_tree_units"), "latency against TTUs, " + wl)
        return out


# ---- HQD ---------------------------------------------------------------------------------------

class Hqd(Section):
    name = "hqd"
    needs = "hqd"

    def build(self):
        ctx = self.ctx
        self.k = {}
        for wl in self.cfg["hqd"]:
            n = resolve_n(ctx, wl, self.cfg["sweep_n"].get(wl, "paper"))
            for ns in self.cfg["hqd_sets"]:
                self.k[(wl, ns)] = self.seeds_of(lambda s: self.add(
                    dict(problem(ctx, wl, n, s), planner="arborist", split="histogram", **{"hqd-sets": ns}), ctx.accel,
                    {"accel.kd.search.top_tree_units": 128}))

    def analyse(self, rows):
        out = ["## Hierarchical Query Distributor (N sets of M TTUs, 128 TTUs)", ""]
        if not self.available:
            rows.put("hqd.n8-over-n1", None, missing=NOT_HQD)
            rows.put("hqd.n8-vs-n16", None, missing=NOT_HQD)
            return out + [NOT_HQD + ".", ""]
        ns = self.cfg["hqd_sets"]
        out += ["Arborist on %s with 128 TTUs in N sets (`--hqd-sets N`, M = 128 / N); speedup over N = 1. Paper: "
                "(8,16) 35.3 %% faster than N = 1, 1.8 %% slower than N = 16." % ACCEL, "",
                "| workload | " + " | ".join("(%d,%d)" % (n, 128 // n) for n in ns) + " |",
                "|---|" + "---:|" * len(ns)]
        g1, g16 = [], []
        for wl in self.cfg["hqd"]:
            L = {n: lat(self.chip, self.k[(wl, n)]) for n in ns}
            out.append("| %s | %s |" % (wl, " | ".join(fmt(ratio(L[ns[0]], L[n]), 3) for n in ns)))
            r1, r16 = ratio(L.get(1), L.get(8)), ratio(L.get(8), L.get(16))
            g1.append(None if r1 is None else (r1 - 1) * 100)
            g16.append(None if r16 is None else (r16 - 1) * 100)
        wl = ", ".join(self.cfg["hqd"])
        rows.put("hqd.n8-over-n1", None if None in g1 else mean(g1), "mean over " + wl)
        rows.put("hqd.n8-vs-n16", None if None in g16 else mean(g16), "mean over " + wl)
        for wl in self.cfg["hqd"]:
            out += embed(self.figure("hqd-" + wl, wl, "hqd-sets"), "latency against HQD sets, " + wl)
        return out


# ---- beta --------------------------------------------------------------------------------------

class Beta(Section):
    name = "beta"

    def build(self):
        ctx = self.ctx
        self.k, self.base = {}, {}
        for wl in self.cfg["sweep"]:
            n = resolve_n(ctx, wl, self.cfg["sweep_n"][wl])
            mt = ctx.workloads[wl]["max_tree"]
            self.base[wl] = self.seeds_of(lambda s: self.add(
                dict(problem(ctx, wl, n, s), planner="arborist", split="histogram", beta=ctx.workloads[wl]["beta"],
                     **{"max-trees": 1}), ctx.accel))
            for b in self.cfg["betas"]:
                self.k[(wl, b)] = self.seeds_of(lambda s: self.add(
                    dict(problem(ctx, wl, n, s), planner="arborist", split="histogram", beta=b,
                         **{"max-trees": mt}), ctx.accel))

    def analyse(self, rows):
        bs = self.cfg["betas"]
        out = ["## beta sensitivity (the Split Detector)", "",
               "Arborist on %s at the workload's MAX_TREE against beta: speedup over MAX_TREE = 1 (one tree) and the "
               "average active trees (parallelism). Paper: parallelism 1.75-5.6, speedup 1.5-3.0x, 2D-City's peak at "
               "beta = 0.5." % ACCEL, "",
               "| workload | | " + " | ".join("beta=%g" % b for b in bs) + " |", "|---|---|" + "---:|" * len(bs)]
        for wl in self.cfg["sweep"]:
            base = lat(self.chip, self.base[wl])
            sp = {b: ratio(base, lat(self.chip, self.k[(wl, b)])) for b in bs}
            par = {}
            for b in bs:
                recs = [self.chip.rec(k) for k in self.k[(wl, b)]]
                par[b] = mean([ratio(res(r, "counters", "accel.manager.active_trees_sum"),
                                     res(r, "counters", "accel.manager.rounds")) for r in recs])
            out.append("| %s | speedup | %s |" % (wl, " | ".join(fmt(sp[b], 3) for b in bs)))
            out.append("| %s | parallelism | %s |" % (wl, " | ".join(fmt(par[b], 3) for b in bs)))
            ok = None not in sp.values()
            rows.put("beta.speedup." + wl, max(sp.values()) if ok else None, "the best over beta %s" %
                     ",".join("%g" % b for b in bs), uses_accel=True)
            rows.put("beta.parallelism." + wl, max(par.values()) if None not in par.values() else None,
                     uses_accel=True)
            if wl == "2d-city":
                rows.put("beta.peak.2d-city", max(bs, key=lambda b: sp[b]) if ok else None, uses_accel=True)
        for wl in WORKLOADS:
            if wl not in self.cfg["sweep"]:
                rows.put("beta.speedup." + wl, None, missing="not run in this mode")
                rows.put("beta.parallelism." + wl, None, missing="not run in this mode")
        if "2d-city" not in self.cfg["sweep"]:
            rows.put("beta.peak.2d-city", None, missing="not run in this mode")
        for wl in self.cfg["sweep"]:
            out += embed(self.figure("beta-" + wl, wl, "beta"), "latency against beta, " + wl)
        return out


# ---- Balance FIFO ------------------------------------------------------------------------------

class BalanceFifo(Section):
    name = "bfifo"

    def build(self):
        ctx = self.ctx
        self.k = {}
        for wl in self.cfg["bf"]:
            n = resolve_n(ctx, wl, self.cfg["sweep_n"].get(wl, self.cfg["n"].get(wl, "paper")))
            for b in self.cfg["banks"]:
                for on in ("true", "false"):
                    self.k[(wl, b, on)] = self.seeds_of(lambda s: self.add(
                        dict(problem(ctx, wl, n, s), planner="fmt", split="histogram"), "asic-tigris+pqr",
                        {"accel.point_mem.banks": b, "accel.pqr.bfifo.enabled": on}))

    def analyse(self, rows):
        bs = self.cfg["banks"]
        out = ["## Balance FIFO against Point Memory banks", "",
               "FMT* on asic-tigris+pqr: speedup of the Balance FIFO on over off at each bank count "
               "(accel.point_mem.banks). Paper: 2.12x at 16 banks.", "",
               "| workload | " + " | ".join("%d banks" % b for b in bs) + " |", "|---|" + "---:|" * len(bs)]
        at16 = []
        for wl in self.cfg["bf"]:
            sp = {b: ratio(lat(self.chip, self.k[(wl, b, "false")]), lat(self.chip, self.k[(wl, b, "true")]))
                  for b in bs}
            out.append("| %s | %s |" % (wl, " | ".join(fmt(sp[b], 3) for b in bs)))
            at16.append(sp.get(16))
        rows.put("bf.banks16", None if None in at16 or not at16 else mean(at16),
                 "mean over " + ", ".join(self.cfg["bf"]))
        for wl in self.cfg["bf"]:
            out += embed(self.figure("bfifo-" + wl, wl, "accel.point_mem.banks"), "latency against banks, " + wl)
        return out


def preset_params(ctx, preset, names):
    """{name: value} of the parameters names after the preset (arborist-vp params --format cfg)."""
    import subprocess
    r = subprocess.run([ctx.vp, "params", "--preset", preset, "--format", "cfg"], capture_output=True, text=True)
    vals = {}
    for line in r.stdout.splitlines():
        if "=" in line and not line.lstrip().startswith("#"):
            k, v = (x.strip() for x in line.split("=", 1))
            vals[k] = v.split("#")[0].strip()
    missing = [n for n in names if n not in vals]
    if r.returncode != 0 or missing:
        raise SystemExit("scripts/reproduce: error: arborist-vp params --preset %s: %s" % (
            preset, r.stderr.strip() or "no " + ", ".join(missing)))
    return {n: vals[n] for n in names}


# ---- Table IV ----------------------------------------------------------------------------------

class FmtFamily(Section):
    name = "fmtfamily"
    PLANNERS = ["fmt", "bfmt", "iafmt", "iabfmt"]
    # IAFMT*/IABFMT* at N = 10k with the golden planners' 4 batches hold about 50k nodes: beyond the
    # presets' state table (512 KiB, 32768 nodes) and KD memories (CAPACITY_STATE_TABLE,
    # CAPACITY_KD_MEMORY). Their points get memories that hold them; capacities, not timing knobs.
    ANYTIME_MEMORY = {"accel.state_mem.size": 2097152, "accel.kd.index_mem.size": 524288,
                      "accel.kd.tree_mem.size": 524288}

    def build(self):
        ctx = self.ctx
        n = self.cfg["t4_n"]
        self.n = n
        self.k, self.t = {}, {}
        preset_memory = preset_params(ctx, ctx.accel, self.ANYTIME_MEMORY)
        for p in self.PLANNERS:
            mem = self.ANYTIME_MEMORY if p.startswith("ia") else preset_memory
            for kd in ("chip", "host"):
                self.k[(p, kd)] = self.seeds_of(lambda s: self.add(
                    dict(problem(ctx, "2d-city", n, s), planner=p, split="histogram", **{"kd-build": kd}), ctx.accel,
                    mem, check=(kd == "chip")))
            self.t[p] = [ctx.golden_timed.add(golden_args({k: str(v) for k, v in dict(
                problem(ctx, "2d-city", n, s), planner=p).items()}, 1, "float64"), r)
                for s in self.cfg["seeds"] for r in range(self.cfg["repeats"])]

    def analyse(self, rows):
        ctx = self.ctx
        nnote = "" if self.n == 10000 else "N = %d (paper N = 10000)" % self.n
        out = ["## Table IV: the FMT* family on 2d-city, N = %d" % self.n, "",
               "Build and search of each planner on %s (the chip's phases at 500 MHz; its total is the query's "
               "latency, "
               "DMA included) and the golden CPU planner (1 thread, float64, KD-tree build and search, wall clock of "
               "this machine, the median of the repeats). The paper's figures in brackets." % ACCEL, "",
               "| planner | CPU build | CPU search | CPU total | chip build | chip search | chip total | speedup | "
               "chip total, host KD build | its speedup |", "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
        sps, kdb = [], []
        for p in self.PLANNERS:
            g = [ctx.golden_timed.rec(k) for k in self.t[p]]
            ok = None not in g
            cb = sorted(res(r, "timing_ms", "kdtree") for r in g)[len(g) // 2] if ok else None
            cs = sorted(res(r, "timing_ms", "search") for r in g)[len(g) // 2] if ok else None
            ct = sorted(cpu_ms(r) for r in g)[len(g) // 2] if ok else None
            recs = [self.chip.rec(k) for k in self.k[(p, "chip")]]
            hb = lat(self.chip, self.k[(p, "host")])
            ok = None not in recs
            b = mean([res(r, "build", "ms") for r in recs]) if ok else None
            s = mean([res(r, "search", "ms") for r in recs]) if ok else None
            t = mean([res(r, "latency_ms") for r in recs]) if ok else None
            sp = ratio(ct, t)
            sps.append(sp)
            kdb.append(ratio(cb, b))
            wall = "; ".join(x for x in [nnote, "CPU: wall clock of this machine"] if x)
            err = first_error(self.chip, self.k[(p, "chip")])
            nd = bool(nnote)
            rows.put("t4.cpu.build." + p, cb, wall, n_differs=nd, wall=True)
            rows.put("t4.cpu.search." + p, cs, wall, n_differs=nd, wall=True)
            rows.put("t4.cpu.total." + p, ct, wall, n_differs=nd, wall=True)
            rows.put("t4.chip.build." + p, b, nnote, uses_accel=True, missing=err, n_differs=nd)
            rows.put("t4.chip.search." + p, s, nnote, uses_accel=True, missing=err, n_differs=nd)
            rows.put("t4.chip.total." + p, t, nnote, uses_accel=True, missing=err, n_differs=nd)
            rows.put("t4.speedup." + p, sp, wall, uses_accel=True, missing=err, wall=True)
            rows.put("t4.hostbuild." + p, ratio(ct, hb), wall, uses_accel=True,
                     missing=first_error(self.chip, self.k[(p, "host")]), wall=True)
            P = lambda f: ctx.paper["t4.%s.%s" % (f, p)]["value"]  # noqa: E731
            cells = "| %s |" + " %s (%s) |" * 7 + " %s | %s (%s) |"
            out.append(cells % (
                p, fmt(cb), fmt(P("cpu.build")), fmt(cs), fmt(P("cpu.search")), fmt(ct), fmt(P("cpu.total")),
                fmt(b), fmt(P("chip.build")), fmt(s), fmt(P("chip.search")), fmt(t), fmt(P("chip.total")),
                fmt(sp), fmt(P("speedup")), fmt(hb), fmt(ratio(ct, hb)), fmt(P("hostbuild"))))
        rows.put("t4.speedup.geomean", None if None in sps else geomean(sps), "CPU: wall clock of this machine",
                 uses_accel=True, wall=True)
        rows.put("t4.kdbuild.max", None if None in kdb else max(kdb),
                 "CPU KD build / chip build, the largest planner; CPU: wall clock of this machine", uses_accel=True,
                 wall=True)
        return out


# ---- the exact mode ----------------------------------------------------------------------------

class Exact(Section):
    name = "exact"

    def build(self):
        ctx = self.ctx
        self.refused = ctx.exact_refused
        self.k = {}
        if self.refused:
            return
        for wl in self.cfg["main"]:
            n = resolve_n(ctx, wl, self.cfg["n"][wl])
            self.k[wl] = self.seeds_of(lambda s: self.add(
                dict(problem(ctx, wl, n, s), planner="arborist-exact", split="histogram"), ctx.accel))

    def analyse(self, rows, main):
        out = ["## The exact mode against Arborist", ""]
        if self.refused:
            for wl in WORKLOADS:
                rows.put("q.exact." + wl, None, missing="not available: the VP refuses --planner arborist-exact")
            return out + ["Not available: the VP refuses `--planner arborist-exact` (%s)." % self.refused, ""]
        out += ["`--planner arborist-exact` on %s against Arborist on the same chip (the main section's points): "
                "latency and path cost, each over FMT*'s cost on asic-tigris; the exact mode's parallelism (trees "
                "with work in flight at a commit, `accel.lpe.exact.in_flight_sum` over `accel.lpe.rob.committed`) "
                "and its speculation success (`accel.lpe.success_ppm`), beside Arborist's trees a round "
                "(`accel.manager.active_trees_sum` over `accel.manager.rounds`)." % ACCEL, "",
                "| workload | exact ms | Arborist ms | exact / Arborist latency | exact cost / FMT* | Arborist cost / "
                "FMT* | exact: trees in flight a commit | exact: speculation success % | Arborist: trees a round |",
                "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
        for wl in self.cfg["main"]:
            e = lat(self.chip, self.k[wl])
            a = lat(main.chip, main.k[(wl, "accel")])
            ce = [ratio(res(self.chip.rec(x), "path_cost"), res(main.chip.rec(f), "path_cost"))
                  for x, f in zip(self.k[wl], main.k[(wl, "tigris")])]
            ca = [ratio(res(main.chip.rec(x), "path_cost"), res(main.chip.rec(f), "path_cost"))
                  for x, f in zip(main.k[(wl, "accel")], main.k[(wl, "tigris")])]
            cev = None if None in ce else max(ce, key=lambda x: abs(x - 1))
            cav = None if None in ca else max(ca, key=lambda x: abs(x - 1))
            rows.put("q.exact." + wl, cev, "chip: exact cost / FMT* (asic-tigris) cost", uses_accel=True,
                     missing=first_error(self.chip, self.k[wl]))
            def per(keys, chip, num, den, scale=1.0):
                vals = [ratio(res(chip.rec(x), "counters", num), res(chip.rec(x), "counters", den)) for x in keys]
                return None if not vals or None in vals else mean(vals) * scale
            par = per(self.k[wl], self.chip, "accel.lpe.exact.in_flight_sum", "accel.lpe.rob.committed")
            succ = mean([res(self.chip.rec(x), "counters", "accel.lpe.success_ppm") for x in self.k[wl]])
            trees = per(main.k[(wl, "accel")], main.chip, "accel.manager.active_trees_sum", "accel.manager.rounds")
            out.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                wl, fmt(e), fmt(a), fmt(ratio(e, a), 3), fmt(cev, 6), fmt(cav, 6), fmt(par, 3),
                fmt(succ / 1e4 if succ is not None else None, 3), fmt(trees, 3)))
        for wl in WORKLOADS:
            if wl not in self.cfg["main"]:
                rows.put("q.exact." + wl, None, missing="not run in this mode")
        return out


# ---- the whole run -----------------------------------------------------------------------------

def run_all(ctx):
    from reproduce import probe_exact
    ctx.golden_check = Golden(ctx, "golden-check", ctx.jobs)
    ctx.golden_timed = Golden(ctx, "golden-timed", 1)
    tmp = os.path.join(ctx.out, "logs")
    ctx.exact_refused = probe_exact(ctx.vp, tmp) if "exact" in ctx.sections else None
    classes = [Main, Lookahead, MaxTree, Ttu, Hqd, Beta, BalanceFifo, FmtFamily, Exact]
    if "exact" in ctx.sections and "main" not in ctx.sections:
        ctx.sections = ["main"] + ctx.sections
    secs = [c(ctx) for c in classes if c.name in ctx.sections]
    for s in secs:
        s.chip.run()
    ctx.golden_check.run()
    ctx.golden_timed.run()
    rows = Rows(ctx)
    body = []
    by = {s.name: s for s in secs}
    for s in secs:
        body += (s.analyse(rows, by["main"]) if s.name == "exact" else s.analyse(rows)) + [""]
    problems = []
    eq_lines, eq_csv = equality(ctx, secs, problems)
    for s in secs:
        for k, r in s.chip.records.items():
            if r["status"] != "ok":
                problems.append("chip point failed: %s %s: %s" % (s.name, sweep.point_label(r["point"]),
                                                                   sweep.last_line(r.get("error"))))
    write_report(ctx, rows, body, eq_lines, eq_csv, problems)
    return {"problems": problems}


def equality(ctx, secs, problems):
    """Each chip point against its golden twin (float32, the same problem and planner): path and cost."""
    lines = ["## The chip against the golden planners", "",
             "Every chip point whose planner has a golden twin (`arborist plan --precision float32` on the same "
             "problem, planner, MAX_TREE, beta and split) claims the same path and cost: timing knobs (presets, "
             "units, "
             "banks, FIFOs, L, discard, HQD sets) change cycles, never results.", "",
             "| section | points compared | path and cost equal | differ |", "|---|---:|---:|---|"]
    table = []
    for s in secs:
        n = eq = 0
        bad = []
        for ck, gk in s.checks:
            c, g = s.chip.rec(ck), ctx.golden_check.rec(gk)
            if c is None or g is None:
                continue
            n += 1
            same = (res(c, "success") == res(g, "success") and res(c, "path") == res(g, "path")
                    and res(c, "path_cost") == res(g, "path_cost"))
            eq += same
            rc, rg = c["result"], g["result"]
            table.append([s.name, ck, gk, rc.get("workload"), rc.get("samples"), rg.get("seed"), rg.get("planner"),
                          res(c, "path_cost"), res(g, "path_cost"), "yes" if same else "no"])
            if not same:
                bad.append(sweep.point_label(s.chip.records[ck]["point"]))
                problems.append("chip differs from the golden %s: %s (chip cost %s, golden %s)" % (
                    rg.get("planner"), bad[-1], res(c, "path_cost"), res(g, "path_cost")))
        if s.checks:
            lines.append("| %s | %d | %d | %s |" % (s.name, n, eq, "; ".join(bad) if bad else "-"))
    return lines, table


def write_report(ctx, rows, body, eq_lines, eq_csv, problems):
    order = [rid for rid in ctx.paper if rid in rows.rows]
    evald = {rid: rows.evaluate(rid) for rid in order}
    counts = {}
    for rid in order:
        st = evald[rid][1]
        if st == "outside band":
            st = "outside band, cause not yet analysed" if evald[rid][2] == "cause not yet analysed" else \
                "outside band, cause named"
        counts[st] = counts.get(st, 0) + 1
    # CSV
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["id", "what", "unit", "paper", "paper_kind", "paper_lo", "paper_hi", "tex_line", "chip", "ratio",
                "band", "status", "cause", "note", "wall_clock"])
    for rid in order:
        r, (ratio_, st, cause) = rows.rows[rid], evald[rid]
        p = r["paper"]
        w.writerow([rid, p["what"], p["unit"], "" if p["value"] is None else repr(p["value"]), p["kind"],
                    "" if p["lo"] is None else repr(p["lo"]), "" if p["hi"] is None else repr(p["hi"]), p["tex_line"],
                    "" if r["chip"] is None else repr(float(r["chip"])), "" if ratio_ is None else "%.4f" % ratio_,
                    band_text(p), st, cause, r["note"], "yes" if r["wall"] else ""])
    with open(os.path.join(ctx.out, "report.csv"), "w") as f:
        f.write(buf.getvalue())
    with open(os.path.join(ctx.out, "equality.csv"), "w") as f:
        ew = csv.writer(f, lineterminator="\n")
        ew.writerow(["section", "chip_key", "golden_key", "workload", "samples", "seed", "planner", "chip_cost",
                     "golden_cost", "equal"])
        for t in eq_csv:
            ew.writerow(["" if x is None else x for x in t])
    # Markdown
    md = ["# The paper's evaluation on the virtual chip", ""]
    if ctx.dev:
        md += ["> **DEVELOPMENT RUN: NOT A REPRODUCTION.** The VP lacks %s. Preset `%s` ran as `%s` (no "
               "Look-ahead Planning Engine, no HQD); the look-ahead, discard and HQD sections are left out. Every row "
               "that used the substitute says so in its note." % ("; ".join(ctx.missing), ACCEL, DEV_ACCEL), ""]
    maps = ", ".join("%s: %s" % (wl, os.path.basename(ctx.maps[wl]) if wl in ctx.maps else "embedded generator")
                     for wl in WORKLOADS)
    md += ["Made by `scripts/reproduce%s` (docs/reproduce.md): mode **%s**, seeds %s. Maps: %s. The chip's latency is "
           "simulated cycles at 500 MHz; the CPU figures are wall clock of this machine (the only columns that "
           "change between two runs). The paper's figures (`scripts/lib/reproduce/paper_values.csv`, each with its "
           "line in the .tex) are in the comparison columns only." % (
               {"default": "", "full": " --full", "smoke": " --smoke"}[ctx.mode], ctx.mode,
               ", ".join(map(str, ctx.cfg["seeds"])), maps), ""]
    md += ["Rows: %s." % ", ".join("%d %s" % (v, k) for k, v in sorted(counts.items())), ""]
    if problems:
        md += ["**Problems:**", ""] + ["- " + p for p in problems] + [""]
    md += body + eq_lines + ["", "## Every row", "",
                             "ratio: chip / paper (a range: 1 inside it, else over the nearer end). A row outside its "
                             "band names its cause from `scripts/lib/reproduce/causes.toml`, or says \"cause not yet "
                             "analysed\".", "",
                             "| id | what | paper | chip | ratio | band | status | cause | tex line | note |",
                             "|---|---|---:|---:|---:|---|---|---|---:|---|"]
    for rid in order:
        r, (ratio_, st, cause) = rows.rows[rid], evald[rid]
        p = r["paper"]
        md.append("| %s | %s | %s %s | %s | %s | %s | %s | %s | %d | %s |" % (
            rid, p["what"], paper_text(p), p["unit"], fmt(r["chip"]), fmt(ratio_, 3), band_text(p), st,
            cause.replace("|", "/"), p["tex_line"], r["note"]))
    with open(os.path.join(ctx.out, "report.md"), "w") as f:
        f.write("\n".join(md) + "\n")
