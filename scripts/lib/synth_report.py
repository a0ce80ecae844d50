#!/usr/bin/env python3
"""Synthesis report of the RTL blocks (scripts/synth-report): yosys's generic synthesis of each
block of the build's manifest (rtl/synth_blocks.jsonl), its cells and flip-flops, beside the
energy model's area of the block at the arborist-accel design point."""
import argparse
import concurrent.futures
import json
import os
import re
import resource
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
    """Cells, flip-flops and memory bits of yosys's `stat` of the flattened top."""
    cells, flops, mem_bits = None, 0, 0
    for line in text.splitlines():
        m = re.match(r"\s*Number of cells:\s+(\d+)", line)
        if m:
            cells = int(m.group(1))
            continue
        m = re.match(r"\s*Number of memory bits:\s+(\d+)", line)
        if m:
            mem_bits = int(m.group(1))
            continue
        m = re.match(r"\s*(\$_\S+)\s+(\d+)\s*$", line)
        if m and FLOP.match(m.group(1)):
            flops += int(m.group(2))
    return cells, flops, mem_bits


def limit_memory(gib):
    """For the yosys child: its address space capped, so that a block too large for this machine
    fails on its own instead of taking the machine's memory."""
    def apply():
        resource.setrlimit(resource.RLIMIT_AS, (gib << 30, gib << 30))
    return apply


def synthesize(block, params, yosys, workdir, timeout, mem_gib):
    """yosys on one block: (cells, flops, memory bits, seconds, error). Generic synthesis with the
    memories mapped to flip-flops (yosys 0.23 loses some of the blocks' multi-port arrays when it
    keeps them as memories); memory bits count what stays a memory."""
    stat = os.path.join(workdir, block["block"] + ".stat")
    chparam = " ".join(f"-set {p.split('=', 1)[0]} {p.split('=', 1)[1]}" for p in params)
    top = block["top"]
    synth = f"synth -flatten -top {top}"
    if not block.get("share", True):
        # synth's coarse steps without `share` (its SAT-based resource sharing), which runs out of
        # memory on deep binary64 datapaths in yosys 0.23; then the rest of synth.
        synth = (f"synth -flatten -top {top} -run begin:coarse; proc; flatten; opt_expr; opt_clean; check; "
                 f"opt -nodffe -nosdff; fsm; opt; wreduce; peepopt; opt_clean; alumacc; opt; memory -nomap; "
                 f"opt_clean; synth -flatten -top {top} -run fine:")
    script = (f"read_verilog -defer -sv {' '.join(block['sources'])}; "
              + (f"chparam {chparam} {top}; " if params else "")
              + f"hierarchy -check -top {top}; {synth}; "
              + f"tee -q -o {stat} stat")
    t0 = time.monotonic()
    try:
        r = subprocess.run([yosys, "-q", "-p", script], capture_output=True, text=True, check=False,
                           timeout=timeout, preexec_fn=limit_memory(mem_gib))
    except subprocess.TimeoutExpired:
        return None, None, None, time.monotonic() - t0, f"yosys took longer than --timeout {timeout} s"
    secs = time.monotonic() - t0
    if r.returncode != 0 or not os.path.isfile(stat):
        text = r.stderr + r.stdout
        err = next((l for l in text.splitlines() if "ERROR" in l), None)
        if err is None and ("std::bad_alloc" in text or "out of memory" in text.lower() or r.returncode < 0):
            err = f"yosys ran out of its {mem_gib} GiB (--memory)"
        return None, None, None, secs, (err or "yosys failed").strip()
    with open(stat, encoding="utf-8") as f:
        cells, flops, mem_bits = parse_stat(f.read())
    if cells is None:
        return None, None, None, secs, "no cell count in yosys's stat"
    return cells, flops, mem_bits, secs, None


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--build-dir", required=True)
    ap.add_argument("--small", action="store_true",
                    help="the blocks' small configurations, each checked to hold its state bits")
    ap.add_argument("--blocks", help="comma-separated blocks (as in arborist-vp --rtl); default: all")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--json", help="also write the rows here")
    ap.add_argument("--yosys", default="yosys")
    ap.add_argument("--timeout", type=float, default=1800, help="seconds per block (default 1800)")
    ap.add_argument("--memory", type=int, default=8, help="GiB of address space per yosys (default 8)")
    a = ap.parse_args()
    if a.jobs < 1:
        fail(f"--jobs {a.jobs}: must be at least 1")
    if a.timeout <= 0 or a.memory < 1:
        fail("--timeout and --memory must be positive")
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
        futs = [(b, pool.submit(synthesize, b, b["small_params"] if a.small else b["params"], a.yosys, work, a.timeout,
                                a.memory))
                for b in blocks]
        for b, fut in futs:
            cells, flops, mem_bits, secs, err = fut.result()
            params = b["small_params"] if a.small else b["params"]
            row = {"block": b["block"], "top": b["top"], "params": params, "cells": cells, "flip_flops": flops, "memory_bits": mem_bits,
                   "model_area_block": b["area_block"], "model_area_mm2": areas.get(b["area_block"]),
                   "yosys_s": round(secs, 1), "error": err}
            if err is None and a.small and flops + mem_bits < b["small_min_flops"]:
                row["error"] = (f"{flops} flip-flops and {mem_bits} memory bits, fewer than the "
                                f"{b['small_min_flops']} bits of state this configuration holds: yosys dropped logic")
            if row["error"]:
                rc = 1
            rows.append(row)
    mode = "small configurations" if a.small else "the chip's parameters"
    print(f"# RTL synthesis (yosys, generic gates, {mode})\n")
    print("| block | top | parameters | cells | flip-flops | memory bits | model area (energy block) | yosys s |")
    print("|---|---|---|---:|---:|---:|---|---:|")
    for r in rows:
        area = (f"{r['model_area_mm2']:.5f} mm^2 ({r['model_area_block']})" if r["model_area_mm2"] is not None
                else f"- ({r['model_area_block']})")
        if r["error"] and r["cells"] is None:
            print(f"| {r['block']} | {r['top']} | {' '.join(r['params'])} | error: {r['error']} | | | {area} | "
                  f"{r['yosys_s']} |")
        else:
            print(f"| {r['block']} | {r['top']} | {' '.join(r['params'])} | {r['cells']} | {r['flip_flops']} | "
                  f"{r['memory_bits']} | {area} | {r['yosys_s']} |")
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
