#!/usr/bin/env python3
"""arborist-vp sweep: run a grid of `arborist-vp run --workload` points into a result store.

    arborist-vp sweep GRID --store DIR [--jobs N] [--backend local|slurm] [--wait] ...

GRID is a TOML or JSON file (docs/sweep.md): `fixed` options and parameters for every point,
`axes` (a cartesian product) and `zip` groups (lists that advance together, one axis of the
product). Every point is one `arborist-vp run` process. The store DIR holds results.jsonl, one
JSON line per point appended under flock in a single write, and results.csv, its table view.
A point already in the store is skipped, so a rerun (or a rerun after kill -9) runs only what
is missing. The Slurm backend submits the pending points as one `sbatch --array` job whose tasks
append into the same store.

Exit codes: 0 every point is in the store and none failed, 1 a point failed (or, with Slurm,
is missing after the array ended), 2 bad input (the grid, the options), 3 the backend cannot
run (no Slurm, sbatch refused the job).
"""
import argparse
import ctypes
import difflib
import fcntl
import hashlib
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_BACKEND = 0, 1, 2, 3
STORE, CSV, LOCK = "results.jsonl", "results.csv", "results.lock"
HEADLINE = ("cycles", "latency_ms", "path_cost", "success")

# The options of `arborist-vp run --workload` a grid may set, with their checks: a kind
# ("int" with a range, "num", "str", "bool" for a switch) or a list of choices.
OPTIONS = {
    "workload": ["2d-city", "2d-maze", "3d-drone", "5d-arm", "7d-arm"],
    "planner": ["fmt", "arborist", "bfmt", "iafmt", "iabfmt", "arborist-exact"],
    "seed": ("int", 0, 1 << 62),
    "samples": ("int", 1, 100000000),
    "preset": "preset",
    "map": "str",
    "cfgs": "str",
    "scenario": ("int", -1, 1 << 30),
    "map-seed": ("int", 0, 1 << 62),
    "radius": "num",
    "start": "str",
    "goal": "str",
    "edge-check": "str",
    "max-trees": ("int", 1, 255),
    "beta": "num",
    "split": ["gap", "histogram"],
    "histogram-bins": ("int", 2, 1 << 15),
    "parents": ["own", "all"],
    "no-termination-check": "bool",
    "no-heuristic": "bool",
    "iterations": ("int", 0, 1000),
    "kd-build": ["chip", "host"],
    "rtl": "str",
    "max-time": "str",
    "max-instructions": ("int", 1, 1 << 63),
    "plan-flags": ("int", 0, 127),
    # The Look-ahead Planning Engine's and the query distributor's flags; a VP without them
    # fails the point with its own message.
    "lookahead": ("int", 0, 1 << 16),
    "discard": ["on", "off"],
    "hqd-sets": ("int", 1, 1 << 16),
}
# The CSV's option columns first in this order, then the others by name, then the parameters.
OPTION_ORDER = ["workload", "planner", "seed", "samples", "preset"]
REQUIRED = ["workload"]


class GridError(Exception):
    """A bad grid: the message names the key."""


def die(msg, code=EXIT_BAD_INPUT):
    sys.stderr.write("arborist-vp sweep: error: %s\n" % msg)
    sys.exit(code)


def say(msg):
    sys.stderr.write("arborist-vp sweep: %s\n" % msg)
    sys.stderr.flush()


# ---- the grid ---------------------------------------------------------------------------------

def load_grid_file(path):
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise GridError("%s: cannot read: %s" % (path, e.strerror))
    if path.endswith(".json"):
        try:
            return json.loads(data.decode("utf-8"))
        except (ValueError, UnicodeDecodeError) as e:
            raise GridError("%s: not valid JSON: %s" % (path, e))
    import tomllib
    try:
        return tomllib.loads(data.decode("utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as e:
        raise GridError("%s: not valid TOML: %s" % (path, e))


def value_text(v):
    """A grid value as the command line takes it."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, str)):
        return str(v)
    if isinstance(v, float):
        return repr(v)
    raise TypeError(type(v).__name__)


def check_option(where, name, v):
    """An option's value, checked; returns its text (presets: a list of names)."""
    spec = OPTIONS[name]
    if spec == "preset":
        names = v if isinstance(v, list) else [v]
        if not names or not all(isinstance(n, str) and n for n in names):
            raise GridError("%s: a preset name or a list of names (applied in order), not %r" % (where, v))
        return list(names)
    if isinstance(v, (list, dict)):
        raise GridError("%s: one value, not %s" % (where, json.dumps(v)))
    if spec == "bool":
        if not isinstance(v, bool):
            raise GridError("%s: true or false (a switch), not %s" % (where, json.dumps(v)))
        return value_text(v)
    if isinstance(spec, list):
        if v not in spec:
            raise GridError("%s: %s is not one of %s" % (where, json.dumps(v), ", ".join(spec)))
        return v
    if isinstance(spec, tuple):
        _, lo, hi = spec
        if isinstance(v, str):
            try:
                v = int(v, 10)
            except ValueError:
                raise GridError("%s: %s is not an integer" % (where, json.dumps(v)))
        if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
            raise GridError("%s: %s: expected an integer from %d to %d" % (where, json.dumps(v), lo, hi))
        return str(v)
    if spec == "num":
        try:
            x = float(v)
        except (TypeError, ValueError):
            x = float("nan")
        if isinstance(v, bool) or not x == x or x in (float("inf"), float("-inf")):
            raise GridError("%s: %s is not a finite number" % (where, json.dumps(v)))
        return value_text(v)
    if not isinstance(v, (str, int, float)) or isinstance(v, bool):
        raise GridError("%s: expected a string, not %s" % (where, json.dumps(v)))
    return value_text(v)


class Grid:
    """The points of a grid file, in order: axes in the file's order, the last varying fastest."""

    def __init__(self, path, param_names):
        raw = load_grid_file(path)
        if not isinstance(raw, dict):
            raise GridError("%s: the grid is a table (fixed, axes, zip)" % path)
        for k in raw:
            if k not in ("fixed", "axes", "zip"):
                raise GridError("%s: unknown key '%s' (a grid has fixed, axes and zip)" % (path, k))
        self.param_names = param_names
        self.where = {}  # (name, value text) -> where the grid first gives it
        self.fixed = {}
        self.axes = []  # [(names, [tuple of values per step])]
        seen = {}
        fixed = raw.get("fixed", {})
        if not isinstance(fixed, dict):
            raise GridError("fixed: a table of NAME = VALUE")
        for name, v in fixed.items():
            self.fixed[name] = self._check("fixed." + name, name, v, seen)
        axes = raw.get("axes", {})
        if not isinstance(axes, dict):
            raise GridError("axes: a table of NAME = [VALUES]")
        for name, vs in axes.items():
            where = "axes." + name
            if not isinstance(vs, list) or not vs:
                raise GridError("%s: a non-empty list of values" % where)
            steps = [(self._check("%s[%d]" % (where, i), name, v, seen if i == 0 else None),)
                     for i, v in enumerate(vs)]
            self.axes.append(([name], steps))
        zips = raw.get("zip", [])
        if isinstance(zips, dict):
            zips = [zips]
        if not isinstance(zips, list):
            raise GridError("zip: a list of tables of NAME = [VALUES] (TOML: [[zip]])")
        for z, group in enumerate(zips):
            if not isinstance(group, dict) or not group:
                raise GridError("zip[%d]: a table of NAME = [VALUES], the lists of one length" % z)
            lengths = {}
            cols = []
            for name, vs in group.items():
                where = "zip[%d].%s" % (z, name)
                if not isinstance(vs, list) or not vs:
                    raise GridError("%s: a non-empty list of values" % where)
                lengths[name] = len(vs)
                cols.append([self._check("%s[%d]" % (where, i), name, v, seen if i == 0 else None)
                             for i, v in enumerate(vs)])
            if len(set(lengths.values())) != 1:
                raise GridError("zip[%d]: the lists advance together and must have one length: %s" % (
                    z, ", ".join("%s has %d" % kv for kv in lengths.items())))
            self.axes.append((list(group), list(zip(*cols))))
        for name in REQUIRED:
            if name not in seen:
                raise GridError("%s: no '%s' in fixed, axes or zip: every point needs one" % (path, name))

    def _check(self, where, name, v, seen):
        """A value of NAME at WHERE (e.g. axes.seed[1]), checked; its text."""
        key = where.split("[")[0]
        if seen is not None:
            if name in seen:
                raise GridError("%s: '%s' is already set by %s" % (key, name, seen[name]))
            seen[name] = key
        if name in OPTIONS:
            t = check_option(where, name, v)
        elif "." in name:
            if name not in self.param_names:
                close = difflib.get_close_matches(name, self.param_names, 3, 0.6)
                hint = "; did you mean %s?" % " or ".join(close) if close else ""
                raise GridError("%s: unknown parameter '%s' (see arborist-vp params)%s" % (key, name, hint))
            if isinstance(v, (list, dict)) or v is None:
                raise GridError("%s: one value, not %s" % (where, json.dumps(v)))
            t = value_text(v)
        else:
            raise GridError("%s: unknown option '%s' (options: %s; parameters are dotted names, see arborist-vp "
                            "params)" % (key, name, ", ".join(OPTIONS)))
        for one in (t if isinstance(t, list) else [t]):
            self.where.setdefault((name, one), where)
        return t

    def points(self):
        """[(index, point)]: point = {"options": {...}, "presets": [...], "params": {...}}."""
        combos = [[]]
        for names, steps in self.axes:
            combos = [c + list(zip(names, s)) for c in combos for s in steps]
        out = []
        for i, combo in enumerate(combos):
            values = dict(self.fixed)
            values.update(combo)
            out.append((i, make_point(values)))
        return out

    def assignments(self):
        """Every (parameter, value) and preset the grid uses, for the VP to check."""
        params, presets = [], []
        pairs = list(self.fixed.items()) + [(n, s[j]) for names, steps in self.axes for s in steps
                                            for j, n in enumerate(names)]
        for name, v in pairs:
            if name == "preset":
                presets += [p for p in v if p not in presets]
            elif "." in name and (name, v) not in params:
                params.append((name, v))
        return params, presets


def make_point(values):
    options, params, presets = {}, {}, []
    for name, v in values.items():
        if name == "preset":
            presets = list(v)
        elif name in OPTIONS:
            options[name] = v
        else:
            params[name] = v
    return {"options": dict(sorted(options.items())), "presets": presets, "params": dict(sorted(params.items()))}


def point_key(point):
    """The point's stable key: a hash of its full configuration."""
    text = json.dumps(point, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


def last_line(text):
    lines = (text or "").splitlines()
    return lines[-1] if lines else ""


def point_label(point):
    opts = point["options"]
    order = [o for o in OPTION_ORDER if o in opts] + [o for o in opts if o not in OPTION_ORDER]
    parts = ["%s=%s" % (o, opts[o]) for o in order]
    if point["presets"]:
        parts.append("preset=" + ",".join(point["presets"]))
    parts += ["%s=%s" % kv for kv in point["params"].items()]
    return " ".join(parts)


def run_args(point, json_path):
    """The `arborist-vp run` arguments of a point (after the binary)."""
    args = ["run", "--quiet", "--json", json_path]
    for p in point["presets"]:
        args += ["--preset", p]
    for name, v in point["options"].items():
        if OPTIONS[name] == "bool":
            if v == "true":
                args.append("--" + name)
        else:
            args += ["--" + name, v]
    for name, v in point["params"].items():
        args += ["--set", "%s=%s" % (name, v)]
    return args


def vp_param_names(vp):
    r = subprocess.run([vp, "params", "--format", "cfg"], capture_output=True, text=True)
    if r.returncode != 0:
        die("%s params --format cfg failed: %s" % (vp, r.stderr.strip()), EXIT_BACKEND)
    names = []
    for line in r.stdout.splitlines():
        line = line.strip()
        if line and not line.startswith("#") and "=" in line:
            names.append(line.split("=", 1)[0].strip())
    return names


def vp_check_values(vp, grid):
    """The VP checks each parameter value and preset the grid uses (one `params` process)."""
    params, presets = grid.assignments()
    args = [vp, "params"]
    for p in presets:
        args += ["--preset", p]
    for name, v in params:
        args += ["--set", "%s=%s" % (name, v)]
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        msg = r.stderr.strip().replace("arborist-vp: error: ", "")
        bad = [("preset", p) for p in presets if msg.startswith("--preset %s:" % p)]
        bad += [(n, v) for n, v in params if msg.startswith("--set %s=%s:" % (n, v))]
        if bad:
            n, v = bad[0]
            raise GridError("%s: %s = %s: %s" % (grid.where.get((n, v), n), n, json.dumps(v), msg.split(": ", 1)[1]))
        raise GridError(msg)


def load_grid(path, vp):
    grid = Grid(path, set(vp_param_names(vp)))
    vp_check_values(vp, grid)
    return grid


# ---- the store --------------------------------------------------------------------------------

class Store:
    """DIR/results.jsonl: one JSON line per point, appended under flock in one write."""

    def __init__(self, path):
        self.dir = os.path.abspath(path)
        os.makedirs(self.dir, exist_ok=True)
        self.path = os.path.join(self.dir, STORE)
        self.lock_path = os.path.join(self.dir, LOCK)
        self.offset = 0
        self.records = {}  # key -> the last record of the key

    def _read_new(self, f):
        """Reads the lines appended since the last read; a torn last line is left for later."""
        f.seek(self.offset)
        data = f.read()
        end = data.rfind(b"\n") + 1
        for line in data[:end].split(b"\n"):
            try:
                rec = json.loads(line)
                self.records[rec["key"]] = rec
            except (ValueError, KeyError, TypeError):
                continue  # a line torn by a crash before this driver's repair, or blank
        self.offset += end

    def refresh(self):
        if not os.path.exists(self.path):
            return self.records
        with open(self.lock_path, "a") as lk:
            fcntl.flock(lk, fcntl.LOCK_SH)
            with open(self.path, "rb") as f:
                self._read_new(f)
        return self.records

    def append(self, rec, replace_failed=False):
        """Appends rec unless its key is already there (a failed one too, unless replace_failed).
        Returns False when another driver recorded the key first."""
        line = (json.dumps(rec, sort_keys=True, separators=(",", ":")) + "\n").encode("utf-8")
        with open(self.lock_path, "a") as lk:
            fcntl.flock(lk, fcntl.LOCK_EX)
            fd = os.open(self.path, os.O_RDWR | os.O_APPEND | os.O_CREAT, 0o644)
            try:
                with os.fdopen(os.dup(fd), "rb") as f:
                    self._read_new(f)
                old = self.records.get(rec["key"])
                if old is not None and (old["status"] == "ok" or not replace_failed):
                    return False
                size = os.fstat(fd).st_size
                if size > self.offset:  # a torn line (a writer killed mid-write): end it
                    line = b"\n" + line
                n = os.write(fd, line)
                if n != len(line):
                    raise OSError("short write to %s" % self.path)
                os.fsync(fd)
                self.offset = size + n
                self.records[rec["key"]] = rec
                return True
            finally:
                os.close(fd)

    def write_csv(self):
        """results.csv from the store: one row per point (its last record), written atomically."""
        import csv
        import io
        recs = sorted(self.refresh().values(), key=lambda r: (r.get("index", 0), r["key"]))
        opts, params = set(), set()
        for r in recs:
            opts.update(r["point"]["options"])
            params.update(r["point"]["params"])
        cols = [o for o in OPTION_ORDER if o in opts or o == "preset"] + sorted(opts - set(OPTION_ORDER))
        cols += sorted(params)
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(["key", "status", "exit_code"] + cols + list(HEADLINE))
        for r in recs:
            p = r["point"]
            row = [r["key"], r["status"], r["exit_code"]]
            for c in cols:
                row.append(",".join(p["presets"]) if c == "preset" else p["options"].get(c, p["params"].get(c, "")))
            res = r.get("result") or {}
            for h in HEADLINE:
                v = res.get(h, "")
                row.append(("true" if v else "false") if isinstance(v, bool) else v)
            w.writerow(row)
        out = os.path.join(self.dir, CSV)
        fd, tmp = tempfile.mkstemp(prefix=".results.", suffix=".csv", dir=self.dir)
        with os.fdopen(fd, "w") as f:
            f.write(buf.getvalue())
        os.replace(tmp, out)
        return out


# ---- running points ---------------------------------------------------------------------------

try:
    _LIBC = ctypes.CDLL("libc.so.6", use_errno=True)
except OSError:
    _LIBC = None


def die_with_parent():
    """The child dies with the driver (kill -9 of the driver leaves no orphaned point)."""
    if _LIBC is not None:
        _LIBC.prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG


class Running:
    def __init__(self, vp, key, index, point, tmpdir, worker):
        self.key, self.index, self.point, self.worker = key, index, point, worker
        self.json = os.path.join(tmpdir, key + ".json")
        self.log = os.path.join(tmpdir, key + ".log")
        self.args = run_args(point, self.json)
        self.start = time.time()
        with open(self.log, "wb") as log:
            self.proc = subprocess.Popen([vp] + self.args, stdin=subprocess.DEVNULL, stdout=log, stderr=log,
                                         preexec_fn=die_with_parent)

    def record(self, timed_out=None):
        """The store line of the finished point."""
        code = self.proc.returncode
        wall = time.time() - self.start
        result = None
        try:
            with open(self.json) as f:
                result = json.load(f)
        except (OSError, ValueError):
            pass
        try:
            with open(self.log, errors="replace") as f:
                lines = [ln.rstrip() for ln in f if ln.strip()]
        except OSError:
            lines = []
        for p in (self.json, self.log):
            try:
                os.unlink(p)
            except OSError:
                pass
        error = None
        if timed_out is not None:
            error = "timed out after %g s (--timeout)" % timed_out
        elif code != 0:
            msgs = [ln for ln in lines if "error" in ln] or lines[-3:]
            error = "\n".join(msgs)[-2000:] if msgs else "exit code %d" % code
            if code < 0:
                error = "killed by signal %d" % -code + ("; " + error if msgs else "")
        status = "ok" if code == 0 and result is not None and timed_out is None else "failed"
        if code == 0 and result is None and error is None:
            error = "exit code 0 but no result JSON"
        return {"key": self.key, "index": self.index, "point": self.point, "status": status, "exit_code": code,
                "error": error, "command": ["arborist-vp"] + self.args[:2] + self.args[4:], "result": result,
                "timing": {"wall_s": round(wall, 4), "host": socket.gethostname(), "worker": self.worker,
                           "finished_unix": round(time.time(), 3)}}


class Progress:
    """A bar on a terminal (points done / failed / ETA), one plain line per point otherwise."""

    def __init__(self, total, skipped, jobs):
        self.total, self.skipped, self.jobs = total, skipped, jobs
        self.done = self.failed = 0
        self.t0 = time.time()
        self.tty = sys.stderr.isatty() and os.environ.get("TERM") != "dumb"
        self.width = 0

    def eta(self):
        n = self.done + self.failed
        if n == 0:
            return "?"
        left = (time.time() - self.t0) / n * (self.total - n)
        return "%d:%02d" % (left // 60, left % 60)

    def point(self, rec, label):
        if rec["status"] == "ok":
            self.done += 1
        else:
            self.failed += 1
        n = self.done + self.failed
        if self.tty:
            self.bar()
            return
        r = rec.get("result") or {}
        cost = r.get("path_cost") if r.get("success") else "none (no path)"
        if rec["status"] == "ok":
            what = "cycles %s, latency_ms %s, path_cost %s" % (r.get("cycles"), r.get("latency_ms"), cost)
        else:
            what = "FAILED (exit code %s): %s" % (rec["exit_code"], last_line(rec["error"]))
        say("[%d/%d] %s %s: %s (%.2f s)" % (n, self.total, rec["key"], label, what, rec["timing"]["wall_s"]))

    def bar(self):
        n = self.done + self.failed
        width = 30
        fill = width * n // self.total if self.total else width
        text = "\r[%s%s] %d/%d done, %d failed, ETA %s " % ("#" * fill, "." * (width - fill), self.done, self.total,
                                                            self.failed, self.eta())
        self.width = max(self.width, len(text))
        sys.stderr.write(text.ljust(self.width))
        sys.stderr.flush()

    def end(self):
        if self.tty:
            sys.stderr.write("\n")


def run_local(vp, store, todo, jobs, timeout, worker, replace_failed, progress):
    """Runs todo [(key, index, point)] with up to jobs processes; appends each result."""
    tmpdir = tempfile.mkdtemp(prefix="run.", dir=os.path.join(store.dir, "tmp"))
    queue = list(todo)
    running = []

    def fill():
        while queue and len(running) < jobs:
            key, index, point = queue.pop(0)
            running.append(Running(vp, key, index, point, tmpdir, "%s:%d" % (worker, len(running))))

    try:
        while queue or running:
            fill()
            # Until a point process ends: blocked in waitid (WNOWAIT leaves it to poll() to reap), or
            # in short naps when a timeout must be watched; a fixed poll interval idled the workers.
            if timeout:
                time.sleep(0.002)
            else:
                try:
                    os.waitid(os.P_ALL, 0, os.WEXITED | os.WNOWAIT)
                except ChildProcessError:
                    pass
            done = []
            for r in list(running):
                timed_out = None
                if r.proc.poll() is None:
                    if timeout and time.time() - r.start > timeout:
                        r.proc.kill()
                        r.proc.wait()
                        timed_out = timeout
                    else:
                        continue
                running.remove(r)
                done.append((r, timed_out))
            # The next points start before the finished ones are recorded (their result read,
            # the store's write synced): a worker does not wait for the driver's bookkeeping.
            fill()
            for r, timed_out in done:
                rec = r.record(timed_out)
                store.append(rec, replace_failed)
                if progress:
                    progress.point(rec, point_label(r.point))
    finally:
        for r in running:
            r.proc.kill()
        shutil.rmtree(tmpdir, ignore_errors=True)


def pending(points, records, retry_failed):
    todo = []
    for index, point in points:
        key = point_key(point)
        rec = records.get(key)
        if rec is None or (retry_failed and rec["status"] != "ok"):
            todo.append((key, index, point))
    return todo


def summary(store, keys):
    recs = store.refresh()
    ok = sum(1 for k in keys if k in recs and recs[k]["status"] == "ok")
    failed = [k for k in keys if k in recs and recs[k]["status"] != "ok"]
    missing = [k for k in keys if k not in recs]
    return ok, failed, missing


def report(store, keys, ran):
    ok, failed, missing = summary(store, keys)
    csv_path = store.write_csv()
    say("%d points: %d ok, %d failed, %d missing (%d run now); %s, %s" % (
        len(keys), ok, len(failed), len(missing), ran, store.path, csv_path))
    recs = store.records
    for k in failed[:10]:
        say("  failed %s %s (exit code %s): %s" % (k, point_label(recs[k]["point"]), recs[k]["exit_code"],
                                                    last_line(recs[k]["error"])))
    return EXIT_OK if not failed and not missing else EXIT_FAILED


# ---- Slurm ------------------------------------------------------------------------------------

def need_slurm(*tools):
    missing = [t for t in tools if shutil.which(t) is None]
    if missing:
        die("--backend slurm: %s not found on PATH: install Slurm's client commands (Debian: slurm-wlm) and point "
            "SLURM_CONF at the cluster, or use --backend local" % ", ".join(missing), EXIT_BACKEND)


def slurm(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def submit_slurm(args, vp, store, todo):
    need_slurm("sbatch", "squeue", "scontrol")
    ping = slurm(["scontrol", "ping"])
    if ping.returncode != 0 or "UP" not in ping.stdout:
        die("--backend slurm: the Slurm controller does not answer (scontrol ping: %s)" % (
            (ping.stdout + ping.stderr).strip() or "no output"), EXIT_BACKEND)
    tasks = max(1, min(args.jobs or min(len(todo), 8), len(todo)))
    sdir = os.path.join(store.dir, "slurm")
    os.makedirs(sdir, exist_ok=True)
    keys = [k for k, _, _ in todo]
    tag = hashlib.sha256(("%d:" % tasks + ",".join(keys)).encode()).hexdigest()[:12]
    points_file = os.path.join(sdir, "points-%s.json" % tag)
    atomic_write(points_file, json.dumps([{"key": k, "index": i, "point": p} for k, i, p in todo], indent=1))
    script = os.path.join(sdir, "job-%s.sh" % tag)
    task_cmd = [sys.executable, os.path.abspath(__file__), "_slurm-task", "--points", points_file, "--store",
                store.dir, "--vp", vp, "--tasks", str(tasks)]
    if args.timeout:
        task_cmd += ["--timeout", str(args.timeout)]
    if args.retry_failed:
        task_cmd.append("--retry-failed")
    atomic_write(script, "#!/bin/sh\n# arborist-vp sweep: task $SLURM_ARRAY_TASK_ID runs every %d-th point of %s\n"
                 "exec %s\n" % (tasks, os.path.basename(points_file), " ".join(shell_quote(a) for a in task_cmd)))
    os.chmod(script, 0o755)
    cmd = ["sbatch", "--parsable", "--array=0-%d" % (tasks - 1), "--job-name=arborist-sweep",
           "--output=" + os.path.join(sdir, "%A_%a.out"), "--chdir=" + store.dir] + (args.slurm_opt or []) + [script]
    r = slurm(cmd)
    if r.returncode != 0:
        die("--backend slurm: sbatch refused the job: %s" % (r.stderr.strip() or r.stdout.strip()), EXIT_BACKEND)
    job = r.stdout.strip().split(";")[0]
    say("submitted %d points as Slurm array job %s (%d tasks); logs in %s" % (len(todo), job, tasks, sdir))
    return job, tasks


def shell_quote(s):
    import shlex
    return shlex.quote(s)


def atomic_write(path, text):
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", dir=os.path.dirname(path))
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def slurm_states(job):
    """{task: (state, exit code)} of an array job, from sacct, or scontrol where there is no accounting."""
    r = slurm(["sacct", "-n", "-P", "-X", "-j", job, "-o", "JobID,State,ExitCode"]) if shutil.which("sacct") else None
    states = {}
    if r is not None and r.returncode == 0:
        for line in r.stdout.splitlines():
            f = line.split("|")
            if len(f) == 3 and "_" in f[0]:
                states[f[0]] = (f[1].split()[0], f[2])
    if states:
        return states
    r = slurm(["scontrol", "-o", "show", "job", job])
    for line in r.stdout.splitlines():
        kv = dict(w.split("=", 1) for w in line.split() if "=" in w)
        if "ArrayTaskId" in kv:
            states["%s_%s" % (kv.get("ArrayJobId", job), kv["ArrayTaskId"])] = (kv.get("JobState", "?"),
                                                                                 kv.get("ExitCode", "?"))
    return states


def wait_slurm(job, store, keys, progress_total):
    """Follows the array in squeue until it has left the queue; shows the store's progress."""
    tty = sys.stderr.isatty()
    last = None
    t0 = time.time()
    while True:
        q = slurm(["squeue", "-h", "-j", job, "-o", "%i %T"])
        if q.returncode != 0 and "Invalid job id" not in q.stderr:
            die("squeue -j %s failed: %s" % (job, q.stderr.strip()), EXIT_BACKEND)
        queued = [ln for ln in q.stdout.splitlines() if ln.strip()]
        ok, failed, missing = summary(store, keys)
        n = ok + len(failed)
        line = "Slurm job %s: %d tasks queued or running; %d/%d points done, %d failed" % (
            job, len(queued), ok, progress_total, len(failed))
        if n:
            left = (time.time() - t0) / n * (progress_total - n)
            line += ", ETA %d:%02d" % (left // 60, left % 60)
        if tty:
            sys.stderr.write("\r" + line.ljust(100))
            sys.stderr.flush()
        elif line != last:
            say(line)
        last = line
        if not queued:
            break
        time.sleep(0.5)
    if tty:
        sys.stderr.write("\n")
    for task, (state, code) in sorted(slurm_states(job).items()):
        if state != "COMPLETED":
            say("Slurm task %s: %s (exit code %s): see %s" % (task, state, code, os.path.join(
                store.dir, "slurm", "%s.out" % task)))


def slurm_task(argv):
    """One array task: every TASKS-th point of the points file, from SLURM_ARRAY_TASK_ID."""
    ap = argparse.ArgumentParser(prog="arborist_sweep.py _slurm-task")
    ap.add_argument("--points", required=True)
    ap.add_argument("--store", required=True)
    ap.add_argument("--vp", required=True)
    ap.add_argument("--tasks", type=int, required=True)
    ap.add_argument("--timeout", type=float, default=0)
    ap.add_argument("--retry-failed", action="store_true")
    a = ap.parse_args(argv)
    task = int(os.environ.get("SLURM_ARRAY_TASK_ID", "0"))
    with open(a.points) as f:
        points = json.load(f)
    mine = [(p["key"], p["index"], p["point"]) for p in points[task::a.tasks]]
    store = Store(a.store)
    todo = [(k, i, p) for k, i, p in mine if k not in pending_filter(store, a.retry_failed)]
    worker = "slurm:%s_%d" % (os.environ.get("SLURM_ARRAY_JOB_ID", "?"), task)
    print("task %d: %d points, %d already in the store" % (task, len(mine), len(mine) - len(todo)), flush=True)
    os.makedirs(os.path.join(store.dir, "tmp"), exist_ok=True)
    run_local(a.vp, store, todo, 1, a.timeout, worker, a.retry_failed, None)
    ok, failed, missing = summary(store, [k for k, _, _ in mine])
    print("task %d: %d ok, %d failed, %d missing" % (task, ok, len(failed), len(missing)), flush=True)
    return EXIT_OK if not missing else EXIT_FAILED


def pending_filter(store, retry_failed):
    recs = store.refresh()
    return {k for k, r in recs.items() if r["status"] == "ok" or not retry_failed}


# ---- main -------------------------------------------------------------------------------------

def default_vp():
    env = os.environ.get("ARBORIST_VP")
    if env:
        return env
    here = os.path.dirname(os.path.abspath(__file__))
    for cand in (os.path.join(here, "..", "arborist-vp"), os.path.join(here, "..", "..", "..", "bin", "arborist-vp")):
        if os.path.isfile(cand) and os.access(cand, os.X_OK):
            return os.path.abspath(cand)
    return "arborist-vp"


def main(argv):
    if argv and argv[0] == "_slurm-task":
        return slurm_task(argv[1:])
    ap = argparse.ArgumentParser(
        prog="arborist-vp sweep", formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Runs every point of a grid (arborist-vp run --workload ...) into a result store: "
                    "DIR/results.jsonl (one JSON line per point) and DIR/results.csv. Points already in the store "
                    "are skipped. See docs/sweep.md.",
        epilog="exit codes:\n  0  every point is in the store, none failed\n  1  a point failed (or is missing after "
               "the Slurm array)\n  2  bad input: the grid or the options\n  3  the backend cannot run (no Slurm, "
               "sbatch refused the job)")
    ap.add_argument("grid", metavar="GRID", help="the grid: a TOML (.toml) or JSON (.json) file")
    ap.add_argument("--store", metavar="DIR", required=True, help="the result store (created if missing)")
    ap.add_argument("--jobs", metavar="N", type=int, default=0,
                    help="local: N worker processes (default 1); slurm: N array tasks (default: one per point, at "
                         "most 8)")
    ap.add_argument("--backend", choices=["local", "slurm"], default="local", help="where the points run")
    ap.add_argument("--wait", action="store_true", help="slurm: follow the array until it ends, then summarise")
    ap.add_argument("--retry-failed", action="store_true", help="run the points recorded as failed again")
    ap.add_argument("--timeout", metavar="S", type=float, default=0, help="a point running longer fails")
    ap.add_argument("--slurm-opt", metavar="OPT", action="append", help="an extra sbatch option (repeatable)")
    ap.add_argument("--dry-run", action="store_true", help="check the grid, list the points and what is pending")
    ap.add_argument("--vp", metavar="PATH", default=default_vp(), help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.jobs < 0:
        die("--jobs %d: expected a positive number" % a.jobs)
    if a.wait and a.backend != "slurm":
        die("--wait follows a Slurm array: it needs --backend slurm (a local sweep always waits)")
    try:
        grid = load_grid(a.grid, a.vp)
    except GridError as e:
        die("grid %s: %s" % (a.grid, e))
    points = grid.points()
    keys = [point_key(p) for _, p in points]
    if len(set(keys)) != len(keys):
        die("grid %s: two points have the same configuration" % a.grid)
    store = Store(a.store)
    todo = pending(points, store.refresh(), a.retry_failed)
    if a.dry_run:
        for index, point in points:
            k = point_key(point)
            print("%s %s %s" % (k, "pending" if any(t[0] == k for t in todo) else "stored", point_label(point)))
        return EXIT_OK
    say("%d points, %d already in the store, %d to run (%s backend)" % (len(points), len(points) - len(todo),
                                                                        len(todo), a.backend))
    os.makedirs(os.path.join(store.dir, "tmp"), exist_ok=True)
    store.write_csv()
    if a.backend == "slurm":
        if not todo:
            return report(store, keys, 0)
        job, _ = submit_slurm(a, a.vp, store, todo)
        if not a.wait:
            say("follow it with: squeue -j %s; results land in %s (rerun the sweep, or add --wait, for the "
                "summary)" % (job, store.path))
            return EXIT_OK
        wait_slurm(job, store, keys, len(points))
        return report(store, keys, len(todo))
    progress = Progress(len(todo), len(points) - len(todo), a.jobs or 1)
    try:
        run_local(a.vp, store, todo, a.jobs or 1, a.timeout, "local:%d" % os.getpid(), a.retry_failed, progress)
    except KeyboardInterrupt:
        progress.end()
        say("interrupted: the points recorded so far are in the store; rerun to go on")
        store.write_csv()
        return 130
    progress.end()
    return report(store, keys, len(todo))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
