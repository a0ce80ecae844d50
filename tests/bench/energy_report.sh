#!/usr/bin/env bash
# energy_report.sh [BUILD_DIR]: the energy model's design points (area, design power; predicted
# from the presets' parameters by arborist-energy-design-points) beside the paper's synthesised
# 16 nm designs, which appear here, in the comparison column, and nowhere in the model. A report,
# not a test: it prints a markdown table and asserts nothing. A row outside +-35 % names the
# cause the model knows of.
set -u
build="${1:-$(dirname "$0")/../../build/release}"
tool="$build/vp/arborist-energy-design-points"
[ -x "$tool" ] || { echo "build first: $tool" >&2; exit 2; }
points="$("$tool")" || { echo "arborist-energy-design-points failed" >&2; exit 1; }
get() { awk -v d="$1" -v f="$2" '$1 == d { for (i = 2; i < NF; i += 2) if ($i == f) print $(i + 1) }' <<<"$points"; }
printf '| design | model design | model area mm^2 | paper area mm^2 | model / paper | model power mW | paper power mW | model / paper | outside 35 %% because |\n'
printf '|---|---|---:|---:|---:|---:|---:|---:|---|\n'
row() {  # row LABEL DESIGN PAPER_AREA PAPER_POWER CAUSE
  local a p ra rp note=""
  a=$(get "$2" area_mm2); p=$(get "$2" design_power_mw)
  ra=$(awk -v x="$a" -v y="$3" 'BEGIN {printf "%.2f", x / y}'); rp=$(awk -v x="$p" -v y="$4" 'BEGIN {printf "%.2f", x / y}')
  awk -v r="$ra" -v s="$rp" 'BEGIN {exit !(r < 0.65 || r > 1.35 || s < 0.65 || s > 1.35)}' && note="$5"
  printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n' "$1" "$2" "$a" "$3" "$ra" "$p" "$4" "$rp" "$note"
}
# The paper: Hardware Baselines (ASIC w/ Tigris) and Accelerator Power and Area (ArboristAccel).
row "ASIC w/ Tigris" asic-tigris 0.635 134.5 \
    "the SRAM macro and unit-area estimates of the table (literature, not this process's libraries)"
row "ArboristAccel" arborist-accel 1.22 379.6 \
    "the LPE's and the HQD's storage is modelled (reorder buffers, Query History and FIFOs), their control logic is not"
