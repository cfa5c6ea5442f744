#!/usr/bin/env bash
# The farm's timings on this machine (medians of 3): one `lantern render` of the Cornell
# box against `lantern farm submit` + `wait` with 1, 2 and 4 tiles and 2 tiles x 2 passes,
# and 16 tiny tasks for the overhead per task. Starts and stops its own local cluster (tools/slurm-local.sh).
# Usage: tools/farm-timings.sh [BUILD_DIR]   (default build)
set -euo pipefail
cd "$(dirname "$0")/.."
L=${1:-build}/tools/lantern
S=scenes/cornell-box.json
export LANTERN_SLURM_DIR=${TMPDIR:-/tmp}/lantern-farm-timings-$$
W=$LANTERN_SLURM_DIR/work
tools/slurm-local.sh up >/dev/null
trap 'tools/slurm-local.sh down >/dev/null; rm -rf "$LANTERN_SLURM_DIR"' EXIT
export SLURM_CONF=$LANTERN_SLURM_DIR/slurm.conf
mkdir -p "$W"
seconds() { local t0; t0=$(date +%s.%N); "$@" >/dev/null 2>&1; awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f\n", b - a }'; }
median() { sort -n | sed -n 2p; }
farm() { "$L" farm submit "$S" -o "$1" "${@:2}" && "$L" farm wait -q "${1%.exr}.farm"; }
args=(--res 128x128 --spp 64 --seed 1 --backend embree)
tiny=(--res 16x16 --spp 1 --seed 1 --backend embree)
echo "one render (128x128, 64 spp, embree): $(for r in 1 2 3; do seconds "$L" render "$S" "${args[@]}" -q --no-png -o "$W/single$r.exr"; done | median) s"
for t in 1 2 4; do
  echo "farm, $t tiles: $(for r in 1 2 3; do seconds farm "$W/f$t-$r.exr" "${args[@]}" --tiles "$t"; done | median) s"
done
echo "farm, 2 tiles x 2 passes (exact sums merged): $(for r in 1 2 3; do seconds farm "$W/p4-$r.exr" "${args[@]}" --tiles 2 --passes 2; done | median) s"
echo "one tiny render (a 16x16 tile of 1 spp): $(for r in 1 2 3; do seconds "$L" render "$S" "${tiny[@]}" --tile 1/16 -q --no-png -o "$W/tiny$r.exr"; done | median) s"
echo "farm, 16 tiny tasks: $(for r in 1 2 3; do seconds farm "$W/t16-$r.exr" "${tiny[@]}" --tiles 16; done | median) s"
