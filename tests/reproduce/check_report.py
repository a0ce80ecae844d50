#!/usr/bin/env python3
"""check_report.py OUT DATA_CSV [--dev] [--same-as OTHER_OUT]: checks a scripts/reproduce report.

- report.md has every section heading, the DEV banner exactly when --dev, and every figure it
  embeds exists as PNG and SVG;
- report.csv has the header, one row per id it names from the paper's data file, the paper's
  value copied unchanged from that file, a known status, and a cause on every row outside its band;
- the chip's path and cost equal the golden planner's for every chip point with a golden twin:
  recomputed here from the stores (stores/*/results.jsonl, stores/golden-check/results.jsonl),
  not read from the report's own column; and equality.csv lists every such pair;
- --same-as: a second run into another folder gave the same report.csv (but the rows timed by the
  wall clock), the same equality.csv and byte-identical figures.
Exit 0 when all hold; 1 with the failures listed.
"""
import csv
import glob
import json
import os
import re
import sys

HEADINGS = ["## Table III: latency", "## Ablation:", "## Look-ahead depth L", "## MAX_TREE", "## Top-Tree Units",
            "## Hierarchical Query Distributor", "## beta sensitivity", "## Balance FIFO", "## Table IV:",
            "## The exact mode against Arborist", "## The chip against the golden planners", "## Every row"]
HEADER = ["id", "what", "unit", "paper", "paper_kind", "paper_lo", "paper_hi", "tex_line", "chip", "ratio", "band",
          "status", "cause", "note", "wall_clock"]
STATUSES = {"in band", "outside band", "not available", "context"}
GOLDEN = {"fmt", "arborist", "bfmt", "iafmt", "iabfmt"}

fails = []


def fail(msg):
    fails.append(msg)


def store(path):
    recs = {}
    with open(path) as f:
        for line in f:
            try:
                r = json.loads(line)
                recs[r["key"]] = r
            except (ValueError, KeyError):
                pass
    return recs


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def main(argv):
    out, data = argv[0], argv[1]
    dev = "--dev" in argv
    other = argv[argv.index("--same-as") + 1] if "--same-as" in argv else None
    md = open(os.path.join(out, "report.md")).read()
    for h in HEADINGS:
        if h not in md:
            fail("report.md: no heading %r" % h)
    banner = "DEVELOPMENT RUN: NOT A REPRODUCTION" in md
    if banner != dev:
        fail("report.md: the DEV banner is %s, expected %s" % ("there" if banner else "missing",
                                                                "there" if dev else "absent"))
    figs = re.findall(r"\]\((figures/[^)]+)\.svg\)", md)
    if not figs:
        fail("report.md embeds no figure")
    for f in figs:
        for ext in ("png", "svg"):
            if not os.path.isfile(os.path.join(out, "%s.%s" % (f, ext))):
                fail("report.md embeds %s.%s, which is missing" % (f, ext))

    paper = {}
    with open(data, newline="") as f:
        for r in csv.DictReader(ln for ln in f if not ln.startswith("#")):
            paper[r["id"]] = r
    rows = read_csv(os.path.join(out, "report.csv"))
    if rows[0] != HEADER:
        fail("report.csv: header %s" % rows[0])
    seen = set()
    for r in rows[1:]:
        d = dict(zip(HEADER, r))
        rid = d["id"]
        if rid not in paper:
            fail("report.csv: row %s is not in %s" % (rid, data))
            continue
        seen.add(rid)
        p = paper[rid]
        for col, src in (("paper", "value"), ("paper_lo", "lo"), ("paper_hi", "hi")):
            if (float(d[col]) if d[col] else None) != (float(p[src]) if p[src] else None):
                fail("report.csv: %s: %s %s is not the data file's %s" % (rid, col, d[col], p[src]))
        if d["tex_line"] != p["tex_line"]:
            fail("report.csv: %s: tex line %s, data file %s" % (rid, d["tex_line"], p["tex_line"]))
        if d["status"] not in STATUSES:
            fail("report.csv: %s: status %r" % (rid, d["status"]))
        if d["status"] == "outside band" and not d["cause"]:
            fail("report.csv: %s is outside its band without a cause" % rid)
        if d["status"] in ("in band", "outside band") and not d["chip"]:
            fail("report.csv: %s: status %s without a chip value" % (rid, d["status"]))
        if dev and "DEV" not in d["note"] and any(s in rid for s in ("t3.accel.", "abl.accel.")):
            fail("report.csv: %s used the substitute preset but its note does not say so" % rid)
        if rid.startswith(("t3.cpu", "t4.cpu.", "t4.speedup.", "t4.hostbuild.", "t4.kdbuild.")) and \
                d["status"] != "context" and d["wall_clock"] != "yes":
            fail("report.csv: %s is a host timing but not marked wall_clock" % rid)
    if len(rows) < 2:
        fail("report.csv: no rows")

    # The chip against the golden planners, from the stores.
    golden = store(os.path.join(out, "stores", "golden-check", "results.jsonl"))
    by_args = {}
    for g in golden.values():
        if g["status"] == "ok":
            by_args[json.dumps(g["point"]["args"])] = g["result"]
    eq = read_csv(os.path.join(out, "equality.csv"))
    listed = {(e[0], e[1]) for e in eq[1:]}
    compared = 0
    for path in sorted(glob.glob(os.path.join(out, "stores", "*", "results.jsonl"))):
        section = os.path.basename(os.path.dirname(path))
        if section.startswith("golden") or section == "figure-data":
            continue
        for k, r in store(path).items():
            o = r["point"]["options"]
            if r["status"] != "ok" or o.get("planner", "fmt") not in GOLDEN or o.get("kd-build") == "host":
                continue
            args = []
            for n in ("workload", "map", "samples", "seed", "planner", "split", "max-trees", "beta", "iterations"):
                if n in o:
                    args += ["--" + n, o[n]]
            args += ["--precision", "float32", "--threads", "1"]
            g = by_args.get(json.dumps(args))
            if g is None:
                fail("%s point %s: no golden run of %s" % (section, k, " ".join(args)))
                continue
            c = r["result"]
            compared += 1
            if (c["path"], c["path_cost"], c["success"]) != (g["path"], g["path_cost"], g["success"]):
                fail("%s point %s: chip cost %s, golden %s: the paths differ" % (section, k, c["path_cost"],
                                                                                  g["path_cost"]))
            if (section, k) not in listed:
                fail("equality.csv does not list %s point %s" % (section, k))
    if compared == 0:
        fail("no chip point was compared with a golden run")
    for e in eq[1:]:
        if e[-1] != "yes":
            fail("equality.csv: %s %s not equal" % (e[0], e[1]))

    if other:
        def steady(path):
            rs = read_csv(path)
            return [r for r in rs if r[-1] != "yes"]
        if steady(os.path.join(out, "report.csv")) != steady(os.path.join(other, "report.csv")):
            fail("report.csv differs between %s and %s beyond the wall-clock rows" % (out, other))
        if read_csv(os.path.join(out, "equality.csv")) != read_csv(os.path.join(other, "equality.csv")):
            fail("equality.csv differs between the two runs")
        for f in sorted(glob.glob(os.path.join(out, "figures", "*"))):
            g = os.path.join(other, "figures", os.path.basename(f))
            if not os.path.isfile(g) or open(f, "rb").read() != open(g, "rb").read():
                fail("figure %s differs between the two runs" % os.path.basename(f))
    for f in fails:
        print("FAIL: " + f)
    print("%s: %d rows, %d chip points equal to the golden, %d figures; %s" % (
        out, len(seen), compared, len(figs), "ok" if not fails else "%d failures" % len(fails)))
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
