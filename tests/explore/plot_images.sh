#!/usr/bin/env bash
# plot_images.sh VP GRID DIR: a small sweep (the three presets x two Bucket-Unit counts x two seeds)
# drawn by `arborist-vp plot`: every figure as PNG and SVG, each PNG decoded (matplotlib's imread)
# to 800 x 500 pixels and of a non-trivial size, each SVG well-formed XML without a date; a second
# drawing is byte-identical (deterministic). Leaves DIR/store for the plot.* bad-input tests.
set -u
vp="$1"; grid="$2"; dir="$3"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$dir"; mkdir -p "$dir"
"$vp" sweep "$grid" --store "$dir/store" >"$dir/sweep.log" 2>&1 || fail "the sweep: $(tail -3 "$dir/sweep.log")"
"$vp" plot "$dir/store" >"$dir/files" 2>"$dir/plot.log" || fail "plot: $(cat "$dir/plot.log")"
"$vp" plot "$dir/store" --out "$dir/again" >/dev/null 2>&1 || fail "the second plot"
"$vp" plot "$dir/store" --x preset --y energy_per_query_uj --out "$dir/one" >"$dir/one.files" 2>&1 \
  || fail "plot --x --y: $(cat "$dir/one.files")"
py="${ARBORIST_PYTHON:-python3}"
"$py" -c 'import matplotlib' 2>/dev/null || py=/usr/bin/python3
"$py" - "$dir" <<'PY' || fail "image check"
import os, sys, filecmp
import xml.etree.ElementTree as ET
import matplotlib
matplotlib.use("Agg")
import matplotlib.image as mpimg
d = sys.argv[1]
files = [l.strip() for l in open(d + "/files") if l.strip()]
stems = sorted(set(os.path.splitext(os.path.basename(f))[0] for f in files))
want = ["ablation", "axis-accel.kd.search.bucket_units", "axis-preset", "axis-seed", "pareto-latency-area",
        "pareto-latency-energy"]
assert stems == want, stems
for s in stems:
    png, svg = d + "/store/plots/%s.png" % s, d + "/store/plots/%s.svg" % s
    size = os.path.getsize(png)
    assert size > 10000, (png, size)
    img = mpimg.imread(png)
    assert img.shape[:2] == (500, 800), (png, img.shape)
    assert img[..., :3].std() > 0.05, (png, "a blank image")
    root = ET.parse(svg).getroot()
    assert root.tag.endswith("svg"), (svg, root.tag)
    text = open(svg).read()
    assert "<dc:date>" not in text, (svg, "a date in the metadata")
    for ext in ("png", "svg"):
        assert filecmp.cmp(d + "/store/plots/%s.%s" % (s, ext), d + "/again/%s.%s" % (s, ext), shallow=False), \
            (s, ext, "differs between two drawings")
    print("%s: png %d bytes, %dx%d; svg %d bytes" % (s, size, img.shape[1], img.shape[0], os.path.getsize(svg)))
one = sorted(os.path.basename(l.strip()) for l in open(d + "/one.files") if l.strip().startswith(d))
assert one == sorted(["axis-preset.png", "axis-preset.svg", "pareto-latency-area.png", "pareto-latency-area.svg",
                      "pareto-latency-energy.png", "pareto-latency-energy.svg", "ablation.png", "ablation.svg"]), one
PY
echo "ok: $(grep -c '' "$dir/files") files drawn and checked, a second drawing byte-identical"
