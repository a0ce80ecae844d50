#!/usr/bin/env python3
"""arborist-vp explore: a design-space search over the VP's parameters (docs/explore.md).

    arborist-vp explore SPEC --study DIR [--trials N] [--sampler-seed S] [--jobs N]

SPEC (TOML or JSON) names the space (parameters of `arborist-vp params` or run options, each a
range or a list of choices), the workloads, samples and seeds of every trial, the objectives
(minimised: latency_ms and the result's energy members, e.g. energy_per_query_uj, area_mm2), the
budget (trials), the sampler and its seed, and a reference design point. Each trial is a grid
(DIR/grids/trial-NNNN.json) whose points run through the sweep tool's machinery into the store
DIR/store; the study is optuna's, in DIR/study.db (SQLite), so a rerun after a kill resumes it: a
trial the kill interrupted is finished with the parameters it had drawn, finished trials are not
run again. The end prints the Pareto front and the configurations that dominate the reference,
each with the --set list that reproduces it, writes DIR/front.json and plots DIR/plots/front.*.

Exit codes: 0 the budget is done, 1 the reference point failed, 2 bad input (the spec, the
options, a study made from another spec), 3 the tool cannot run (no optuna, the study is in use).
"""
import argparse
import fcntl
import json
import math
import os
import sys
import warnings

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import arborist_sweep as sweep  # noqa: E402
import arborist_plot as plot  # noqa: E402

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_CANNOT_RUN = 0, 1, 2, 3
PROG = "arborist-vp explore"
STUDY_NAME = "arborist-explore"
SPEC_KEYS = ("budget", "sampler", "sampler_seed", "population", "objectives", "workloads", "samples", "seeds",
             "timeout", "fixed", "space", "reference")
SAMPLERS = ("auto", "nsga2", "tpe", "random")
# Objectives that are one figure per configuration (the same on every point): not averaged.
AREA_LIKE = ("area_mm2", "design_power_mw", "backing_area_mm2")


class SpecError(Exception):
    """A bad spec: the message names the key."""


def die(msg, code=EXIT_BAD_INPUT):
    sys.stderr.write("%s: error: %s\n" % (PROG, msg))
    sys.exit(code)


def say(msg):
    sys.stderr.write("%s: %s\n" % (PROG, msg))
    sys.stderr.flush()


# ---- the spec ---------------------------------------------------------------------------------

def is_int(v):
    return isinstance(v, int) and not isinstance(v, bool)


def is_num(v):
    return (isinstance(v, (int, float)) and not isinstance(v, bool)) and math.isfinite(v)


def load_spec(path, trials=None, sampler_seed=None):
    """The spec, checked for structure (values are checked by the VP later); CLI overrides applied."""
    try:
        raw = sweep.load_grid_file(path)
    except sweep.GridError as e:
        raise SpecError(str(e))
    if not isinstance(raw, dict):
        raise SpecError("the spec is a table (budget, objectives, workloads, space, ...)")
    for k in raw:
        if k not in SPEC_KEYS:
            raise SpecError("unknown key '%s' (a spec has %s)" % (k, ", ".join(SPEC_KEYS)))
    s = {"budget": raw.get("budget", 20), "sampler": raw.get("sampler", "auto"),
         "sampler_seed": raw.get("sampler_seed", 0), "objectives": raw.get("objectives"),
         "workloads": raw.get("workloads"), "samples": raw.get("samples"), "seeds": raw.get("seeds", [1]),
         "timeout": raw.get("timeout", 0), "fixed": raw.get("fixed", {}), "space": raw.get("space"),
         "reference": raw.get("reference", {})}
    if trials is not None:
        s["budget"] = trials
    if sampler_seed is not None:
        s["sampler_seed"] = sampler_seed
    if not is_int(s["budget"]) or s["budget"] < 1:
        raise SpecError("budget: the number of trials, an integer >= 1, not %s" % json.dumps(s["budget"]))
    if s["sampler"] not in SAMPLERS:
        raise SpecError("sampler: %s is not one of %s" % (json.dumps(s["sampler"]), ", ".join(SAMPLERS)))
    if not is_int(s["sampler_seed"]) or not 0 <= s["sampler_seed"] < 2 ** 32:
        raise SpecError("sampler_seed: an integer from 0 to 2^32-1, not %s" % json.dumps(s["sampler_seed"]))
    objs = s["objectives"]
    if not isinstance(objs, list) or not objs or not all(isinstance(o, str) and o for o in objs):
        raise SpecError("objectives: a non-empty list of metric names (latency_ms, energy_per_query_uj, area_mm2, "
                        "...), not %s" % json.dumps(objs))
    if len(set(objs)) != len(objs):
        raise SpecError("objectives: a metric named twice: %s" % ", ".join(objs))
    for key in ("workloads", "seeds"):
        if not isinstance(s[key], list) or not s[key]:
            raise SpecError("%s: a non-empty list, not %s" % (key, json.dumps(s[key])))
    if s["samples"] is not None and not is_int(s["samples"]):
        raise SpecError("samples: an integer, not %s" % json.dumps(s["samples"]))
    if not is_num(s["timeout"]) or s["timeout"] < 0:
        raise SpecError("timeout: seconds a point may run (0: no limit), not %s" % json.dumps(s["timeout"]))
    for key in ("fixed", "reference"):
        if not isinstance(s[key], dict):
            raise SpecError("%s: a table of NAME = VALUE" % key)
    for name in ("workload", "seed", "samples"):
        if name in s["fixed"]:
            raise SpecError("fixed.%s: set by the spec's %ss" % (name, name) if name != "samples" else
                            "fixed.samples: set by the spec's samples")
    space = s["space"]
    if not isinstance(space, dict) or not space:
        raise SpecError("space: a table of NAME = {low, high[, step, log]} or {choices = [...]}, not empty")
    s["space"] = {name: check_dimension("space." + name, d) for name, d in space.items()}
    for name in s["reference"]:
        if name not in s["space"] and "." not in name and name not in sweep.OPTIONS:
            raise SpecError("reference.%s: unknown option (reference values are space or fixed names)" % name)
    # Defaults from the spec file's budget, not --trials: extending a study keeps its sampler.
    file_budget = raw.get("budget", 20) if is_int(raw.get("budget", 20)) else s["budget"]
    s["tpe_startup"] = max(2, min(10, file_budget // 3))
    pop = raw.get("population", max(4, min(50, file_budget // 4)))
    if not is_int(pop) or pop < 2:
        raise SpecError("population: NSGA-II's population size, an integer >= 2, not %s" % json.dumps(pop))
    s["population"] = pop
    if s["sampler"] == "auto":
        s["sampler"] = "nsga2" if len(objs) > 1 else "tpe"
    return s


def check_dimension(where, d):
    """A dimension of the space: {"choices": [...]}, or {"low", "high", "step", "log"} (ints or floats)."""
    if not isinstance(d, dict):
        raise SpecError("%s: {low = A, high = B[, step = S, log = true]} or {choices = [...]}, not %s" % (
            where, json.dumps(d)))
    for k in d:
        if k not in ("choices", "low", "high", "step", "log"):
            raise SpecError("%s: unknown key '%s' (choices, or low, high, step, log)" % (where, k))
    if "choices" in d:
        c = d["choices"]
        if len(d) != 1:
            raise SpecError("%s: choices, or a range (low, high): not both" % where)
        if not isinstance(c, list) or not c or not all(isinstance(v, (bool, int, float, str)) for v in c):
            raise SpecError("%s.choices: a non-empty list of values, not %s" % (where, json.dumps(c)))
        if len(set(map(json.dumps, c))) != len(c):
            raise SpecError("%s.choices: a value given twice" % where)
        return {"choices": list(c)}
    if "low" not in d or "high" not in d:
        raise SpecError("%s: a range needs low and high (or give choices)" % where)
    lo, hi, step, log = d["low"], d["high"], d.get("step"), d.get("log", False)
    if not is_num(lo) or not is_num(hi) or lo >= hi:
        raise SpecError("%s: low < high, two finite numbers, not %s and %s" % (where, json.dumps(lo), json.dumps(hi)))
    if not isinstance(log, bool):
        raise SpecError("%s.log: true or false" % where)
    if log and lo <= 0:
        raise SpecError("%s: a log range needs low > 0" % where)
    kind = "int" if is_int(lo) and is_int(hi) and (step is None or is_int(step)) else "float"
    if step is not None and (not is_num(step) or step <= 0):
        raise SpecError("%s.step: a positive number" % where)
    if step is not None and log:
        raise SpecError("%s: step and log together are not supported by optuna" % where)
    return {"kind": kind, "low": lo, "high": hi, "step": step, "log": log}


def grid_message(msg):
    """A sweep grid error about a generated grid, in the spec's names."""
    for old, new in (("axes.workload", "workloads"), ("axes.seed", "seeds"), ("axes.", "space."),
                     ("fixed.samples", "samples")):
        msg = msg.replace(old, new)
    return msg


def write_grid(path, fixed, axes):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    sweep.atomic_write(path, json.dumps({"fixed": fixed, "axes": axes}, indent=1, sort_keys=True) + "\n")


def spec_fixed(spec, extra=None):
    fixed = dict(spec["fixed"])
    if spec["samples"] is not None:
        fixed["samples"] = spec["samples"]
    fixed.update(extra or {})
    return fixed


def point_axes(spec):
    return {"workload": spec["workloads"], "seed": spec["seeds"]}


def check_spec_with_vp(spec, vp, gdir):
    """The space's names and bounds, the workloads, seeds and the reference, checked by sweep and the VP."""
    names = set(sweep.vp_param_names(vp))
    axes = point_axes(spec)
    for name, d in spec["space"].items():
        if "choices" in d:
            axes[name] = d["choices"]
        else:
            axes[name] = [d["low"], d["high"]] if d["kind"] == "int" else [float(d["low"]), float(d["high"])]
    path = os.path.join(gdir, "space.json")
    write_grid(path, spec_fixed(spec), axes)
    try:
        grid = sweep.Grid(path, names)
        sweep.vp_check_values(vp, grid)
    except sweep.GridError as e:
        raise SpecError(grid_message(str(e).replace(path + ": ", "")))
    path = os.path.join(gdir, "reference.json")
    write_grid(path, spec_fixed(spec, spec["reference"]), point_axes(spec))
    try:
        ref = sweep.Grid(path, names)
        sweep.vp_check_values(vp, ref)
    except sweep.GridError as e:
        raise SpecError("reference: " + grid_message(str(e).replace(path + ": ", "")).replace("fixed.", "reference."))
    return names


# ---- running a configuration ------------------------------------------------------------------

def run_config(vp, spec, names, store, grid_path, params, jobs):
    """Runs the points of one configuration (params over fixed, every workload and seed) into the
    store; returns (objective values or None, error, the records)."""
    write_grid(grid_path, spec_fixed(spec, params), point_axes(spec))
    try:
        grid = sweep.Grid(grid_path, names)
        sweep.vp_check_values(vp, grid)
    except sweep.GridError as e:
        return None, grid_message(str(e)), []
    points = grid.points()
    todo = sweep.pending(points, store.refresh(), False)
    if todo:
        sweep.run_local(vp, store, todo, jobs, spec["timeout"], "explore:%d" % os.getpid(), False, None)
    recs = store.refresh()
    out = [recs.get(sweep.point_key(p)) for _, p in points]
    bad = [r for r in out if r is None or r["status"] != "ok"]
    if bad:
        r = bad[0]
        return None, "point %s failed: %s" % (sweep.point_label(r["point"]), sweep.last_line(r["error"])) if r \
            else "a point is missing from the store", out
    values = []
    for obj in spec["objectives"]:
        vs = [plot.metric(r, obj) for r in out]
        if any(v is None for v in vs):
            return None, "objective %s: not in the result of %s" % (obj, sweep.point_label(out[0]["point"])), out
        values.append(aggregate(obj, vs))
    return values, None, out


def aggregate(obj, vs):
    """An objective over a configuration's points: the geometric mean (per-configuration figures:
    their value); a zero or negative value makes it the arithmetic mean."""
    if obj in AREA_LIKE or len(vs) == 1:
        return vs[0]
    if all(v > 0 for v in vs):
        return math.exp(sum(math.log(v) for v in vs) / len(vs))
    return sum(vs) / len(vs)


def set_list(spec, params):
    """The command-line settings of a configuration's parameters: --set NAME=VALUE, --OPTION VALUE."""
    out = []
    for name in sorted(params):
        text = sweep.value_text(params[name])
        if "." in name:
            out.append("--set %s=%s" % (name, text))
        elif sweep.OPTIONS.get(name) == "bool":
            if params[name]:
                out.append("--" + name)
        else:
            out.append("--%s %s" % (name, text))
    return out


# ---- the study --------------------------------------------------------------------------------

def make_sampler(optuna, spec, number):
    """The sampler of trial NUMBER, seeded from the spec's seed and the number: trial k draws the
    same parameters from the same finished trials, so a resumed study is the uninterrupted one."""
    seed = (spec["sampler_seed"] * 1000003 + number * 7919) % (2 ** 32)
    if spec["sampler"] == "nsga2":
        return optuna.samplers.NSGAIISampler(population_size=spec["population"], seed=seed)
    if spec["sampler"] == "tpe":
        return optuna.samplers.TPESampler(seed=seed, n_startup_trials=spec["tpe_startup"])
    return optuna.samplers.RandomSampler(seed=seed)


def suggest(trial, spec):
    params = {}
    for name, d in spec["space"].items():
        if "choices" in d:
            params[name] = trial.suggest_categorical(name, d["choices"])
        elif d["kind"] == "int":
            params[name] = trial.suggest_int(name, d["low"], d["high"], step=d["step"] or 1, log=d["log"])
        else:
            params[name] = trial.suggest_float(name, float(d["low"]), float(d["high"]), step=d["step"], log=d["log"])
    return params


def study_spec_text(spec):
    """The spec as the study records it: everything but the budget (a rerun may extend it)."""
    return json.dumps({k: v for k, v in spec.items() if k != "budget"}, sort_keys=True)


def open_study(optuna, spec, ddir):
    storage = optuna.storages.RDBStorage("sqlite:///" + os.path.join(ddir, "study.db"))
    directions = ["minimize"] * len(spec["objectives"])
    study = optuna.create_study(study_name=STUDY_NAME, storage=storage, directions=directions,
                                load_if_exists=True, sampler=make_sampler(optuna, spec, 0))
    mine = study_spec_text(spec)
    theirs = study.user_attrs.get("spec")
    if theirs is None:
        study.set_user_attr("spec", mine)
    elif theirs != mine:
        old, new = json.loads(theirs), json.loads(mine)
        diff = [k for k in sorted(set(old) | set(new)) if old.get(k) != new.get(k)]
        die("study %s was made from another spec (%s differ): use a new --study DIR, or the spec it was made "
            "from" % (ddir, ", ".join(diff)))
    return study


def evaluate(optuna, study, trial, spec, vp, names, store, ddir, jobs):
    params = suggest(trial, spec)
    grid_path = os.path.join(ddir, "grids", "trial-%04d.json" % trial.number)
    values, error, recs = run_config(vp, spec, names, store, grid_path, params, jobs)
    trial.set_user_attr("set", set_list(spec, params))
    trial.set_user_attr("keys", [r["key"] for r in recs if r])
    label = " ".join(set_list(spec, params))
    if values is None:
        trial.set_user_attr("error", error)
        study.tell(trial, state=optuna.trial.TrialState.FAIL)
        say("trial %d FAILED: %s: %s" % (trial.number, label, error))
    else:
        study.tell(trial, values)
        say("trial %d: %s: %s" % (trial.number, label, objective_text(spec, values)))


def objective_text(spec, values):
    return ", ".join("%s %.6g" % (o, v) for o, v in zip(spec["objectives"], values))


def lock_study(ddir):
    f = open(os.path.join(ddir, "explore.lock"), "a")
    try:
        fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        die("study %s is in use by another arborist-vp explore" % ddir, EXIT_CANNOT_RUN)
    return f


def main(argv):
    ap = argparse.ArgumentParser(
        prog=PROG, description="Searches the parameter space with optuna (NSGA-II for several objectives, TPE for "
                               "one), each trial's points through the sweep tool into DIR/store; the study in "
                               "DIR/study.db, resumed by a rerun. Prints the Pareto front and the configurations "
                               "that dominate the spec's reference. See docs/explore.md.",
        epilog="exit codes: 0 the budget is done, 1 the reference point failed, 2 bad input, 3 the tool cannot run "
               "(no optuna, the study is in use)")
    ap.add_argument("spec", metavar="SPEC", help="the search: a TOML (.toml) or JSON (.json) file")
    ap.add_argument("--study", metavar="DIR", required=True, help="the study's folder (created if missing)")
    ap.add_argument("--trials", metavar="N", type=int, help="the budget, over the spec's")
    ap.add_argument("--sampler-seed", metavar="S", type=int, help="the sampler's seed, over the spec's")
    ap.add_argument("--jobs", metavar="N", type=int, default=1, help="local workers for a trial's points")
    ap.add_argument("--no-plot", action="store_true", help="do not draw DIR/plots/front.*")
    ap.add_argument("--vp", metavar="PATH", default=sweep.default_vp(), help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.jobs < 1:
        die("--jobs %d: expected a positive number" % a.jobs)
    try:
        spec = load_spec(a.spec, a.trials, a.sampler_seed)
    except SpecError as e:
        die("spec %s: %s" % (a.spec, e))
    optuna = plot.need_module("optuna", "python3-optuna", PROG)
    if not a.no_plot:
        plot.need_module("matplotlib", "python3-matplotlib", PROG)
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    warnings.filterwarnings("ignore", module="optuna")
    ddir = os.path.abspath(a.study)
    os.makedirs(ddir, exist_ok=True)
    lock = lock_study(ddir)
    try:
        names = check_spec_with_vp(spec, a.vp, os.path.join(ddir, "grids"))
    except SpecError as e:
        die("spec %s: %s" % (a.spec, e))
    os.makedirs(os.path.join(ddir, "store", "tmp"), exist_ok=True)
    store = sweep.Store(os.path.join(ddir, "store"))
    # The reference first: it checks the objectives against a result before any trial runs.
    ref_values, ref_error, ref_recs = run_config(a.vp, spec, names, store, os.path.join(ddir, "grids", "reference.json"),
                                                 spec["reference"], a.jobs)
    if ref_values is None:
        good = [r for r in ref_recs if r and r["status"] == "ok"]
        missing = [o for o in spec["objectives"] if good and plot.metric(good[0], o) is None]
        if missing:
            metrics = sorted(n for n in plot.metric_names(good[0]) if not n.startswith("counters."))
            die("spec %s: objectives: %s: not a metric of the result (metrics: %s, counters.NAME)" % (
                a.spec, ", ".join(missing), ", ".join(metrics)))
        die("the reference point failed (%s): %s" % (" ".join(set_list(spec, spec["reference"])) or "the fixed "
                                                     "configuration", ref_error), EXIT_FAILED)
    study = open_study(optuna, spec, ddir)
    TS = optuna.trial.TrialState
    # A trial a kill interrupted: finished with the parameters it had drawn (the store keeps its points).
    for t in study.get_trials(deepcopy=False, states=(TS.RUNNING,)):
        say("trial %d was interrupted: finishing it" % t.number)
        study.sampler = make_sampler(optuna, spec, t.number)
        trial = optuna.trial.Trial(study, t._trial_id)
        evaluate(optuna, study, trial, spec, a.vp, names, store, ddir, a.jobs)
    done = len(study.get_trials(deepcopy=False, states=(TS.COMPLETE, TS.FAIL)))
    say("study %s: %d of %d trials done, %s sampler (seed %d), objectives %s" % (
        ddir, done, spec["budget"], spec["sampler"], spec["sampler_seed"], ", ".join(spec["objectives"])))
    while done < spec["budget"]:
        number = len(study.get_trials(deepcopy=False))
        study.sampler = make_sampler(optuna, spec, number)
        trial = study.ask()
        evaluate(optuna, study, trial, spec, a.vp, names, store, ddir, a.jobs)
        done += 1
    store.write_csv()
    rc = finish(spec, study, TS, ddir, store, ref_values, ref_error, not a.no_plot)
    lock.close()
    return rc


def distinct(trials):
    """Trials of distinct configurations (a sampler may draw one twice), the first of each."""
    out, seen = [], set()
    for t in trials:
        cfg = tuple(t.user_attrs.get("set", []))
        if cfg not in seen:
            seen.add(cfg)
            out.append(t)
    return out


def finish(spec, study, TS, ddir, store, ref_values, ref_error, draw):
    """Prints and writes the front and the configurations dominating the reference; plots."""
    objs = spec["objectives"]
    trials = study.get_trials(deepcopy=False)
    complete = [t for t in trials if t.state == TS.COMPLETE]
    failed = [t for t in trials if t.state == TS.FAIL]
    print("study %s: %d trials (%d complete, %d failed), %s sampler (seed %d), objectives %s" % (
        ddir, len(trials), len(complete), len(failed), spec["sampler"], spec["sampler_seed"], ", ".join(objs)))
    front_idx = plot.pareto_front([tuple(t.values) for t in complete])
    front = distinct(sorted((complete[i] for i in front_idx), key=lambda t: (tuple(t.values), t.number)))
    ref_label = " ".join(set_list(spec, spec["reference"]) + ["over"]) + " " if spec["reference"] else ""
    ref_label += "the spec's fixed configuration" + (" (preset %s)" % spec["fixed"]["preset"] if "preset" in
                                                      spec["fixed"] else "")
    if ref_values is None:
        print("reference (%s): FAILED: %s" % (ref_label, ref_error))
    else:
        print("reference (%s): %s" % (ref_label, objective_text(spec, ref_values)))
    for t in failed:
        print("failed trial %d: %s: %s" % (t.number, " ".join(t.user_attrs.get("set", [])),
                                           sweep.last_line(t.user_attrs.get("error") or "interrupted")))
    print("Pareto front: %d configurations" % len(front))
    for t in front:
        print("  trial %d: %s" % (t.number, objective_text(spec, t.values)))
        print("    %s" % " ".join(t.user_attrs.get("set", [])))
    dom = []
    if ref_values is not None:
        dom = distinct(t for t in sorted(complete, key=lambda t: (tuple(t.values), t.number))
                       if plot.dominates(t.values, ref_values))
        print("dominating the reference: %d configurations" % len(dom))
        for t in dom:
            print("  trial %d: %s (%s)" % (t.number, objective_text(spec, t.values), ", ".join(
                "%s %+.1f%%" % (o, 100.0 * (v / r - 1.0)) if r else o for o, v, r in zip(objs, t.values, ref_values))))
            print("    %s" % " ".join(t.user_attrs.get("set", [])))
            rec = store.records.get((t.user_attrs.get("keys") or [None])[0])
            if rec:
                print("    reproduce: %s" % " ".join(sweep.shell_quote(c) for c in rec["command"]))

    def entry(t):
        return {"trial": t.number, "values": dict(zip(objs, t.values)), "params": t.params,
                "set": t.user_attrs.get("set", []), "grid": os.path.join("grids", "trial-%04d.json" % t.number)}
    doc = {"objectives": objs, "trials": len(trials), "complete": len(complete), "failed": len(failed),
           "reference": {"set": set_list(spec, spec["reference"]), "error": ref_error,
                         "values": dict(zip(objs, ref_values)) if ref_values else None},
           "front": [entry(t) for t in front], "dominating": [entry(t) for t in dom]}
    sweep.atomic_write(os.path.join(ddir, "front.json"), json.dumps(doc, indent=1, sort_keys=True) + "\n")
    if draw and complete:
        written = plot.plot_study(objs, [t.values for t in complete], ref_values, os.path.join(ddir, "plots"), PROG)
        print("plots: %s" % ", ".join(written))
    return EXIT_OK if ref_values is not None else EXIT_FAILED


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
