#!/usr/bin/env python3
"""Synthesis report of the RTL blocks (scripts/synth-report): yosys's generic synthesis of each
block of the build's manifest (rtl/synth_blocks.jsonl), its cells and flip-flops, beside the
energy model's area of the block at the arborist-accel design point."""
import argparse
import concurrent.futures
import json
import os
import re
import subprocess
import sys
import tempfile
import time

FLOP = re.compile(r"^\$_(S?DFF|DFFE|SDFFE|SDFFCE|ALDFF|ALDFFE|DFFSR|DFFSRE|DLATCH|SR)")


def fail(msg):
    print(f"synth-report: {msg}", file=sys.stderr)
    sys.exit(2)


def load_manifest(build):
    path = os.path.join(build, "rtl", "synth_blocks.jsonl")
    if not os.path.isfile(path):
        fail(f"{path}: no manifest (configure and build the project first)")
    with open(path, encoding="utf-8") as f:
        return [json.loads(line) for line in f if line.strip()]


def model_areas(build):
    """The energy model's per-block area (mm^2) at the arborist-accel design point."""
    tool = os.path.join(build, "vp", "arborist-energy-design-points")
    if not os.access(tool, os.X_OK):
        return {}
    out = subprocess.run([tool, "--blocks"], capture_output=True, text=True, check=False).stdout
    areas, point = {}, None
    for line in out.splitlines():
        if not line.startswith(" "):
            point = line.split()[0] if line.split() else None
            continue
        cols = line.split()
        if point == "arborist-accel" and len(cols) >= 4 and cols[3] == "mm^2":
            areas[cols[0]] = float(cols[2])
    return areas


def parse_stat(text):
    """Cells and flip-flops of yosys's `stat` of the flattened top."""
    cells, flops = None, 0
    for line in text.splitlines():
        m = re.match(r"\s*Number of cells:\s+(\d+)", line)
        if m:
            cells = int(m.group(1))
            continue
        m = re.match(r"\s*(\$_\S+)\s+(\d+)\s*$", line)
        if m and FLOP.match(m.group(1)):
            flops += int(m.group(2))
    return cells, flops


def synthesize(block, params, yosys, workdir):
    """yosys on one block: (cells, flops, seconds, error)."""
    stat = os.path.join(workdir, block["block"] + ".stat")
    chparam = " ".join(f"-set {p.split('=', 1)[0]} {p.split('=', 1)[1]}" for p in params)
    script = (f"read_verilog -defer -sv {' '.join(block['sources'])}; "
              + (f"chparam {chparam} {block['top']}; " if params else "")
              + f"hierarchy -check -top {block['top']}; synth -flatten -top {block['top']}; "
              + f"tee -q -o {stat} stat")
    t0 = time.monotonic()
    r = subprocess.run([yosys, "-q", "-p", script], capture_output=True, text=True, check=False)
    secs = time.monotonic() - t0
    if r.returncode != 0 or not os.path.isfile(stat):
        err = next((l for l in (r.stderr + r.stdout).splitlines() if "ERROR" in l), "yosys failed")
        return None, None, secs, err.strip()
    with open(stat, encoding="utf-8") as f:
        cells, flops = parse_stat(f.read())
    if cells is None:
        return None, None, secs, "no cell count in yosys's stat"
    return cells, flops, secs, None


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--build-dir", required=True)
    ap.add_argument("--small", action="store_true",
                    help="the blocks' small configurations, each checked to hold its state bits")
    ap.add_argument("--blocks", help="comma-separated blocks (as in arborist-vp --rtl); default: all")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--json", help="also write the rows here")
    ap.add_argument("--yosys", default="yosys")
    a = ap.parse_args()
    if a.jobs < 1:
        fail(f"--jobs {a.jobs}: must be at least 1")
    blocks = load_manifest(a.build_dir)
    known = [b["block"] for b in blocks]
    if a.blocks:
        want = a.blocks.split(",")
        bad = [w for w in want if w not in known]
        if bad:
            fail(f"--blocks {a.blocks}: {', '.join(bad)} has no RTL (blocks with RTL: {', '.join(known)})")
        blocks = [b for b in blocks if b["block"] in want]
    if subprocess.run(["sh", "-c", f"command -v {a.yosys}"], capture_output=True).returncode != 0:
        fail(f"--yosys {a.yosys}: not found (Debian's package yosys)")
    areas = model_areas(a.build_dir)
    rows, rc = [], 0
    with tempfile.TemporaryDirectory() as work, concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        futs = [(b, pool.submit(synthesize, b, b["small_params"] if a.small else b["params"], a.yosys, work))
                for b in blocks]
        for b, fut in futs:
            cells, flops, secs, err = fut.result()
            params = b["small_params"] if a.small else b["params"]
            row = {"block": b["block"], "top": b["top"], "params": params, "cells": cells, "flip_flops": flops,
                   "model_area_block": b["area_block"], "model_area_mm2": areas.get(b["area_block"]),
                   "yosys_s": round(secs, 1), "error": err}
            if err is None and a.small and flops < b["small_min_flops"]:
                row["error"] = (f"{flops} flip-flops, fewer than the {b['small_min_flops']} bits of state this "
                                f"configuration holds: yosys dropped logic")
            if row["error"]:
                rc = 1
            rows.append(row)
    mode = "small configurations" if a.small else "the chip's parameters"
    print(f"# RTL synthesis (yosys, generic gates, {mode})\n")
    print("| block | top | parameters | cells | flip-flops | model area (energy block) | yosys s |")
    print("|---|---|---|---:|---:|---|---:|")
    for r in rows:
        area = (f"{r['model_area_mm2']:.5f} mm^2 ({r['model_area_block']})" if r["model_area_mm2"] is not None
                else f"- ({r['model_area_block']})")
        if r["error"] and r["cells"] is None:
            print(f"| {r['block']} | {r['top']} | {' '.join(r['params'])} | error: {r['error']} | | {area} | "
                  f"{r['yosys_s']} |")
        else:
            print(f"| {r['block']} | {r['top']} | {' '.join(r['params'])} | {r['cells']} | {r['flip_flops']} | "
                  f"{area} | {r['yosys_s']} |")
    for r in rows:
        if r["error"]:
            print(f"synth-report: {r['block']}: {r['error']}", file=sys.stderr)
    if a.json:
        with open(a.json, "w", encoding="utf-8") as f:
            json.dump(rows, f, indent=1)
            f.write("\n")
    return rc


if __name__ == "__main__":
    sys.exit(main())
