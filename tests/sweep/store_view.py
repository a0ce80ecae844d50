#!/usr/bin/env python3
"""store_view.py STORE: the store's records sorted by key, without their timing (host, worker,
wall time), one JSON line each: two stores of the same points give the same bytes."""
import json
import sys

recs = {}
with open(sys.argv[1] + "/results.jsonl") as f:
    for line in f:
        r = json.loads(line)
        r.pop("timing")
        recs.setdefault(r["key"], []).append(json.dumps(r, sort_keys=True))
for key in sorted(recs):
    for line in recs[key]:
        print(line)
