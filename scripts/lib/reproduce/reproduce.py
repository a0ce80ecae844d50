#!/usr/bin/env python3
"""The paper's evaluation reproduced on the virtual chip (docs/reproduce.md).

Runs every chip point through `arborist-vp sweep` (one resumable store per section under
OUT/stores/), the golden planners through `arborist plan` (stores of the same format), draws the
figures with `arborist-vp plot`'s module and writes OUT/report.md and OUT/report.csv. The paper's
figures come from paper_values.csv (with their .tex lines) and appear only in the comparison
column; a row outside its band names the cause in causes.toml or says "cause not yet analysed".

Exit codes: 0 the report is written; 1 a point failed or a chip path differs from the golden one
where the report claims they are equal (the report is still written); 2 bad input; 3 the VP
lacks a feature the report needs (preset arborist-accel, --lookahead, --discard, --hqd-sets,
accel.lpe.*, accel.kd.hqd.*), unless --dev-substitute.
"""
import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "vp", "apps", "sweep"))
import arborist_sweep as sweep  # noqa: E402

PROG = "scripts/reproduce"
WORKLOADS = ["2d-city", "2d-maze", "3d-drone", "5d-arm", "7d-arm"]
# The real maps the paper's workloads name (docs/workloads.md), under the data folder.
REAL_MAPS = {
    "2d-city": "boston_city/Boston_0_1024.map",
    "2d-maze": "maze512/maze512-32-9.map",
    "3d-drone": "octomap_geb079/geb079.bt",
    "5d-arm": "rtrbench_arm/Map-C.txt",
    "7d-arm": "rtrbench_arm/Map-C.txt",
}
ACCEL = "arborist-accel"
DEV_ACCEL = "asic-tigris+pqr+toolbox"
TOOLBOX = "asic-tigris+pqr+toolbox"
GOLDEN_PLANNERS = ("fmt", "arborist", "bfmt", "iafmt", "iabfmt")
N_CAUSE = "this mode's N differs from the paper's (see the note): an absolute time compares at --full"
EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_MISSING = 0, 1, 2, 3

# The modes: which workloads each section runs, at which N, with which seeds. "paper" is the
# workload's N from `arborist workloads` (the paper's Evaluation Settings table).
MODES = {
    "smoke": dict(
        seeds=[1], main=["2d-city", "3d-drone"], n={"2d-city": 2000, "3d-drone": 2000},
        sweep=["2d-city"], sweep_n={"2d-city": 2000}, maxtree=["2d-city"], bf=["2d-city"], hqd=["2d-city"],
        lookahead=[0, 1, 2], max_trees=[1, 2, 4, 8], ttus=[64, 128], betas=[0.5, 1.0], banks=[8, 16],
        hqd_sets=[1, 8, 16], t4_n=2000, threads=[1, 2], repeats=1),
    "default": dict(
        seeds=[1], main=WORKLOADS, n={w: "paper" for w in WORKLOADS},
        sweep=WORKLOADS,
        sweep_n={"2d-city": "paper", "2d-maze": "paper", "3d-drone": "paper", "5d-arm": "paper", "7d-arm": 3000},
        maxtree=["2d-city", "2d-maze"], bf=["2d-city", "3d-drone"], hqd=["2d-city", "3d-drone"],
        lookahead=[0, 1, 2, 5, 10], max_trees=[1, 2, 3, 4, 5, 6, 7, 8], ttus=[64, 128],
        betas=[0.25, 0.5, 0.75, 1.0, 1.5], banks=[4, 8, 16, 32], hqd_sets=[1, 2, 4, 8, 16], t4_n=10000,
        threads=[1, 2, 4], repeats=3),
    "full": dict(
        seeds=[1, 2, 3], main=WORKLOADS, n={w: "paper" for w in WORKLOADS},
        sweep=WORKLOADS, sweep_n={w: "paper" for w in WORKLOADS},
        maxtree=["2d-city", "2d-maze"], bf=WORKLOADS, hqd=WORKLOADS,
        lookahead=[0, 1, 2, 3, 5, 10], max_trees=[1, 2, 3, 4, 5, 6, 7, 8], ttus=[16, 32, 64, 128],
        betas=[0.25, 0.5, 0.75, 1.0, 1.5], banks=[4, 8, 16, 32], hqd_sets=[1, 2, 4, 8, 16], t4_n=10000,
        threads=[1, 2, 4], repeats=5),
}


def die(msg, code=EXIT_BAD_INPUT):
    sys.stderr.write("%s: error: %s\n" % (PROG, msg))
    sys.exit(code)


def say(msg):
    sys.stderr.write("%s: %s\n" % (PROG, msg))
    sys.stderr.flush()


# ---- inputs: the paper's values, the causes, the workloads -------------------------------------

def load_paper(path):
    rows = {}
    with open(path, newline="") as f:
        lines = [ln for ln in f if not ln.startswith("#")]
    for i, r in enumerate(csv.DictReader(lines)):
        where = "%s: row %d (%s)" % (path, i + 1, r.get("id"))
        if None in r or any(v is None for v in r.values()):
            die("%s: expected the header's %d columns" % (where, len(lines[0].split(","))))
        if r["kind"] not in ("value", "range", "atleast", "context"):
            die("%s: kind %r is not value, range, atleast or context" % (where, r["kind"]))
        try:
            for k in ("value", "lo", "hi"):
                r[k] = float(r[k]) if r[k] != "" else None
            r["tex_line"] = int(r["tex_line"])
        except ValueError as e:
            die("%s: %s" % (where, e))
        if r["id"] in rows:
            die("%s: id given twice" % where)
        rows[r["id"]] = r
    return rows


def load_causes(path):
    import tomllib
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except (OSError, tomllib.TOMLDecodeError) as e:
        die("%s: %s" % (path, e))
    out = {}
    for k, v in data.items():
        if not isinstance(v, dict) or not isinstance(v.get("cause"), str):
            die("%s: [%s]: a table with cause = \"...\"" % (path, k))
        out[k] = v["cause"]
    return out


def workload_table(golden):
    """{name: {dims, N, beta, MAX_TREE, L}} from `arborist workloads`."""
    r = subprocess.run([golden, "workloads"], capture_output=True, text=True)
    if r.returncode != 0:
        die("%s workloads failed: %s" % (golden, r.stderr.strip()), EXIT_MISSING)
    out = {}
    for line in r.stdout.splitlines()[1:]:
        f = line.split()
        if len(f) >= 6 and f[0] in WORKLOADS:
            out[f[0]] = dict(dims=int(f[1]), N=int(f[2]), beta=f[3], max_tree=int(f[4]), L=int(f[5]))
    missing = [w for w in WORKLOADS if w not in out]
    if missing:
        die("%s workloads does not list %s" % (golden, ", ".join(missing)), EXIT_MISSING)
    return out


# ---- what the VP offers ------------------------------------------------------------------------

def vp_features(vp):
    def out(*args):
        r = subprocess.run([vp] + list(args), capture_output=True, text=True)
        return r.stdout + r.stderr
    presets = [ln.split(":", 1)[0] for ln in out("presets").splitlines() if ln and not ln[0].isspace() and ":" in ln]
    helptext = out("run", "--help")
    params = set(sweep.vp_param_names(vp))
    f = {
        "preset arborist-accel": ACCEL in presets,
        "run --lookahead": "--lookahead" in helptext,
        "run --discard": "--discard" in helptext,
        "run --hqd-sets": "--hqd-sets" in helptext,
        "parameters accel.lpe.*": any(p.startswith("accel.lpe.") for p in params),
        "parameters accel.kd.hqd.{enabled,sets,history_entries}":
            all("accel.kd.hqd." + n in params for n in ("enabled", "sets", "history_entries")),
    }
    return f, presets


def probe_exact(vp, tmp):
    """None when the VP runs --planner arborist-exact, else its refusal."""
    j = os.path.join(tmp, "probe-exact.json")
    r = subprocess.run([vp, "run", "--workload", "2d-city", "--samples", "200", "--planner", "arborist-exact",
                        "--quiet", "--json", j], capture_output=True, text=True)
    if r.returncode == 2 and "--planner" in r.stderr:
        return sweep.last_line(r.stderr)
    return None


# ---- chip points through arborist-vp sweep -----------------------------------------------------

class Chip:
    """The chip's points of one section: a grid of explicit points (one zip group), one store."""

    def __init__(self, ctx, name):
        self.ctx, self.name = ctx, name
        self.points = []  # point dicts: {"options": {...}, "presets": [...], "params": {...}}
        self.keys = []
        self.records = {}

    def add(self, options, preset, params=None):
        opts = {k: str(v) for k, v in options.items() if v is not None}
        p = {"options": dict(sorted(opts.items())), "presets": [preset],
             "params": dict(sorted((k, str(v)) for k, v in (params or {}).items()))}
        k = sweep.point_key(p)
        if k not in self.keys:
            self.points.append(p)
            self.keys.append(k)
        return k

    def grid(self):
        names = None
        for p in self.points:
            n = sorted(list(p["options"]) + ["preset"] + list(p["params"]))
            if names is not None and n != names:
                raise AssertionError("section %s: points set different names: %s / %s" % (self.name, names, n))
            names = n
        cols = {}
        for p in self.points:
            for k, v in p["options"].items():
                cols.setdefault(k, []).append(v)
            cols.setdefault("preset", []).append(p["presets"][0])
            for k, v in p["params"].items():
                cols.setdefault(k, []).append(v)
        return {"zip": [cols]}

    def run(self):
        if not self.points:
            return
        ctx = self.ctx
        gpath = os.path.join(ctx.out, "grids", self.name + ".json")
        with open(gpath, "w") as f:
            json.dump(self.grid(), f, indent=1, sort_keys=True)
        store = os.path.join(ctx.out, "stores", self.name)
        log = os.path.join(ctx.out, "logs", self.name + ".log")
        say("section %s: %d chip points (store %s)" % (self.name, len(self.points), os.path.relpath(store, ctx.root)))
        t0 = time.time()
        with open(log, "w") as lf:
            r = subprocess.run([ctx.vp, "sweep", gpath, "--store", store, "--jobs", str(ctx.jobs)],
                               stdout=lf, stderr=subprocess.STDOUT)
        if r.returncode not in (0, 1):
            die("arborist-vp sweep %s failed (exit %d): see %s" % (gpath, r.returncode, log), EXIT_FAILED)
        ctx.timings.append((self.name, time.time() - t0))
        self.records = sweep.Store(store).refresh()

    def rec(self, key):
        r = self.records.get(key)
        return r if r and r["status"] == "ok" and r.get("result") else None

    def error(self, key):
        r = self.records.get(key)
        if r is None:
            return "not run"
        return None if r["status"] == "ok" else sweep.last_line(r.get("error")) or "exit %s" % r["exit_code"]


def res(rec, *path):
    v = rec["result"] if rec else None
    for p in path:
        if not isinstance(v, dict):
            return None
        v = v.get(p)
    return v


def mean(xs):
    xs = [x for x in xs if x is not None]
    return sum(xs) / len(xs) if xs else None


def geomean(xs):
    xs = [x for x in xs if x is not None and x > 0]
    return math.exp(sum(math.log(x) for x in xs) / len(xs)) if xs else None


# ---- golden planners through arborist plan -----------------------------------------------------

class Golden:
    """Runs of `arborist plan`, kept in a store (results.jsonl, the sweep's format and locking)."""

    def __init__(self, ctx, name, jobs):
        self.ctx, self.name, self.jobs = ctx, name, jobs
        self.store = sweep.Store(os.path.join(ctx.out, "stores", name))
        self.todo = {}

    def add(self, args, repeat=0):
        """The run of `arborist plan ARGS`; repeat > 0 makes a separate run of the same arguments (timing)."""
        k = sweep.point_key([args, repeat] if repeat else args)
        self.todo[k] = args
        return k

    def _one(self, k, args, tmp):
        j = os.path.join(tmp, k + ".json")
        t0 = time.time()
        r = subprocess.run([self.ctx.golden, "plan"] + args + ["--json", j], capture_output=True, text=True)
        result = None
        if r.returncode == 0 and os.path.exists(j):
            with open(j) as f:
                result = json.load(f)
        rec = {"key": k, "index": 0, "point": {"options": {}, "presets": [], "params": {}, "args": args},
               "status": "ok" if result is not None else "failed", "exit_code": r.returncode,
               "error": None if result is not None else r.stderr.strip()[-2000:], "command": ["plan"] + args,
               "result": result, "timing": {"wall_s": round(time.time() - t0, 3)}}
        self.store.append(rec, replace_failed=True)

    def run(self):
        have = self.store.refresh()
        todo = [(k, a) for k, a in self.todo.items() if k not in have or have[k]["status"] != "ok"]
        if todo:
            say("golden %s: %d runs of arborist plan (%d stored)" % (self.name, len(todo), len(self.todo) - len(todo)))
        tmp = os.path.join(self.store.dir, "tmp")
        os.makedirs(tmp, exist_ok=True)
        t0 = time.time()
        with ThreadPoolExecutor(max_workers=self.jobs) as ex:
            list(ex.map(lambda ka: self._one(ka[0], ka[1], tmp), todo))
        shutil.rmtree(tmp, ignore_errors=True)
        self.ctx.timings.append(("golden " + self.name, time.time() - t0))
        return self.store.refresh()

    def rec(self, key):
        r = self.store.records.get(key)
        return r if r and r["status"] == "ok" else None


def golden_args(opts, threads=1, precision="float32"):
    """`arborist plan` arguments of the golden twin of a chip point's problem and planner."""
    a = []
    for name in ("workload", "map", "samples", "seed", "planner", "split", "max-trees", "beta", "iterations"):
        if name in opts:
            a += ["--" + name, opts[name]]
    return a + ["--precision", precision, "--threads", str(threads)]


def cpu_ms(rec):
    """A golden run's planning time: KD-tree build plus search (host wall clock; sampling left out)."""
    t = res(rec, "timing_ms")
    return (t["kdtree"] + t["search"]) if t else None


# ---- rows --------------------------------------------------------------------------------------

class Rows:
    def __init__(self, ctx):
        self.ctx = ctx
        self.rows = {}

    def put(self, rid, chip, note="", uses_accel=False, missing=None, n_differs=False, wall=False):
        """Row rid: the chip's value (None: missing says why). n_differs: an absolute time at another N than
        the paper's, whose gap that N explains unless causes.toml says more. wall: a figure from the host's
        wall clock (the golden planners' timing), which differs between runs."""
        p = self.ctx.paper.get(rid)
        if p is None:
            raise AssertionError("row %s: not in paper_values.csv" % rid)
        notes = [n for n in [note] if n]
        if uses_accel and self.ctx.dev:
            notes.append("DEV: %s ran as %s" % (ACCEL, DEV_ACCEL))
        self.rows[rid] = dict(paper=p, chip=chip, note="; ".join(notes), missing=missing, n_differs=n_differs,
                              wall=wall)

    def evaluate(self, rid):
        row = self.rows[rid]
        p, chip = row["paper"], row["chip"]
        band = p["band"]
        if p["kind"] == "context":
            return None, "context", ""
        if chip is None:
            return None, "not available", row["missing"] or "no chip value"
        if p["kind"] == "value":
            ratio = chip / p["value"] if p["value"] else None
        elif p["kind"] == "range":
            ratio = 1.0 if p["lo"] <= chip <= p["hi"] else (chip / p["hi"] if chip > p["hi"] else
                                                             (chip / p["lo"] if p["lo"] else None))
        else:
            ratio = 1.0 if chip >= p["lo"] else (chip / p["lo"] if p["lo"] else None)
        if band.startswith("rel:"):
            f = float(band[4:])
            ok = ratio is not None and (ratio >= 1 - f if p["kind"] == "atleast" else abs(ratio - 1) <= f)
        elif band.startswith("abs:"):
            ok = abs(chip - p["value"]) <= float(band[4:])
        elif band == "eq":
            ok = chip == p["value"]
        else:
            raise AssertionError("row %s: band %s" % (rid, band))
        if ok:
            return ratio, "in band", ""
        cause = self.ctx.causes.get(rid)
        if not cause and row["n_differs"]:
            cause = N_CAUSE
        return ratio, "outside band", cause if cause else "cause not yet analysed"


def paper_text(p):
    if p["kind"] == "range":
        return "%g-%g" % (p["lo"], p["hi"])
    if p["kind"] == "atleast":
        return ">= %g" % p["lo"]
    return "%g" % p["value"]


def band_text(p):
    b = p["band"]
    if b.startswith("rel:"):
        return "+-%d %%" % round(float(b[4:]) * 100)
    if b.startswith("abs:"):
        return "+-%s %s" % (b[4:], p["unit"])
    return {"eq": "equal", "none": "-"}[b]


def fmt(x, digits=4):
    if x is None:
        return "-"
    if isinstance(x, str):
        return x
    if x != 0 and (abs(x) >= 1e5 or abs(x) < 1e-3):
        return "%.4g" % x
    return ("%%.%dg" % digits) % x if abs(x) < 10 ** digits else "%.0f" % x


# ---- the context -------------------------------------------------------------------------------

class Ctx:
    pass


def resolve_n(ctx, wl, spec):
    return ctx.workloads[wl]["N"] if spec == "paper" else int(spec)


def problem(ctx, wl, n, seed):
    o = {"workload": wl, "samples": n, "seed": seed}
    if ctx.maps.get(wl):
        o["map"] = ctx.maps[wl]
    return o


def main(argv):
    ap = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--full", action="store_true", help="the paper's N everywhere, three seeds, every workload")
    g.add_argument("--smoke", action="store_true", help="a minute's run of every section on small problems")
    ap.add_argument("--jobs", type=int, default=2, help="chip points at once (default 2)")
    ap.add_argument("--out", help="the output folder (default build/reproduce, build/reproduce-smoke, -full)")
    ap.add_argument("--build-dir", default=os.path.join(ROOT, "build", "release"))
    ap.add_argument("--data", help="the real maps (default $ARBORIST_WORKLOAD_DATA or ../shared/workloads)")
    ap.add_argument("--no-real-maps", action="store_true", help="the embedded generators for every workload")
    ap.add_argument("--dev-substitute", action="store_true",
                    help="development aid: run preset %s as %s when the VP lacks it (also "
                         "ARBORIST_REPRODUCE_DEV=1); the report says so on top" % (ACCEL, DEV_ACCEL))
    ap.add_argument("--sections", help="a comma-separated subset of the sections (default all)")
    a = ap.parse_args(argv)
    if a.jobs < 1:
        die("--jobs %d: at least 1" % a.jobs)
    mode = "full" if a.full else "smoke" if a.smoke else "default"
    ctx = Ctx()
    ctx.mode, ctx.cfg, ctx.jobs, ctx.root = mode, MODES[mode], a.jobs, ROOT
    ctx.vp = os.path.join(a.build_dir, "vp", "arborist-vp")
    ctx.golden = os.path.join(a.build_dir, "host", "arborist")
    for t in (ctx.vp, ctx.golden):
        if not os.access(t, os.X_OK):
            die("%s: not built (run scripts/reproduce without --no-build, or build the release preset)" % t)
    ctx.out = os.path.abspath(a.out or os.path.join(ROOT, "build", "reproduce" + ("" if mode == "default" else
                                                                                  "-" + mode)))
    ctx.paper = load_paper(os.path.join(HERE, "paper_values.csv"))
    ctx.causes = load_causes(os.path.join(HERE, "causes.toml"))
    unknown = sorted(set(ctx.causes) - set(ctx.paper))
    if unknown:
        die("causes.toml: rows not in paper_values.csv: %s" % ", ".join(unknown))
    ctx.workloads = workload_table(ctx.golden)
    sections = ["main", "lookahead", "maxtree", "ttu", "hqd", "beta", "bfifo", "fmtfamily", "exact"]
    if a.sections:
        chosen = a.sections.split(",")
        bad = [s for s in chosen if s not in sections]
        if bad:
            die("--sections %s: unknown (sections: %s)" % (",".join(bad), ", ".join(sections)))
        sections = [s for s in sections if s in chosen]
    ctx.sections = sections

    # What the VP offers; a missing feature stops the run unless the development aid is on.
    feats, presets = vp_features(ctx.vp)
    missing = [k for k, v in feats.items() if not v]
    ctx.dev = False
    if missing:
        if not (a.dev_substitute or os.environ.get("ARBORIST_REPRODUCE_DEV") == "1"):
            die("the VP (%s) lacks what the report needs: %s.\n  These land with the Look-ahead Planning Engine "
                "and the HQD. For development only, --dev-substitute (or ARBORIST_REPRODUCE_DEV=1) runs preset "
                "%s as %s and leaves the look-ahead, discard and HQD sections out; the report then says so on "
                "top." % (ctx.vp, "; ".join(missing), ACCEL, DEV_ACCEL), EXIT_MISSING)
        if ACCEL in presets:
            die("--dev-substitute: the VP has preset %s but not: %s; build it whole" % (ACCEL, "; ".join(missing)),
                EXIT_MISSING)
        ctx.dev = True
    ctx.missing = missing
    ctx.accel = DEV_ACCEL if ctx.dev else ACCEL
    ctx.has_lpe = not ctx.dev

    data = a.data or os.environ.get("ARBORIST_WORKLOAD_DATA") or os.path.join(ROOT, "..", "shared", "workloads")
    ctx.maps = {}
    if not a.no_real_maps:
        for wl, rel in REAL_MAPS.items():
            p = os.path.abspath(os.path.join(data, rel))
            if os.path.isfile(p):
                ctx.maps[wl] = p
    for d in ("grids", "stores", "logs", "figures"):
        os.makedirs(os.path.join(ctx.out, d), exist_ok=True)
    shutil.rmtree(os.path.join(ctx.out, "figures"))
    os.makedirs(os.path.join(ctx.out, "figures"))
    ctx.timings = []
    t_start = time.time()
    say("mode %s, %d jobs, output %s%s" % (mode, ctx.jobs, ctx.out, " (DEV: %s as %s)" % (ACCEL, DEV_ACCEL)
                                            if ctx.dev else ""))

    import reproduce_sections as sec
    report = sec.run_all(ctx)
    wall = time.time() - t_start
    with open(os.path.join(ctx.out, "timing.txt"), "w") as f:
        f.write("mode %s, jobs %d: %.1f s wall\n" % (mode, ctx.jobs, wall))
        for name, s in ctx.timings:
            f.write("  %-24s %8.1f s\n" % (name, s))
    say("report: %s, %s (%.0f s wall; per section in %s)" % (
        os.path.join(ctx.out, "report.md"), os.path.join(ctx.out, "report.csv"), wall,
        os.path.join(ctx.out, "timing.txt")))
    for line in report["problems"]:
        say(line)
    return EXIT_FAILED if report["problems"] else EXIT_OK


if __name__ == "__main__":
    sys.path.insert(0, HERE)
    sys.exit(main(sys.argv[1:]))
