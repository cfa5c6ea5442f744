#!/usr/bin/env bash
# Equal-error comparison of Lantern (GPU megakernel, GPU wavefront, Embree backend) with
# Mitsuba 3 on the Cornell box: for each sample count, each renderer's whole-process wall
# time (median of --runs) and its RMSE against a high-spp Mitsuba 3 reference, as a
# markdown table. Not part of CI: it needs Mitsuba 3 in a virtual environment
# (python3 -m venv VENV && VENV/bin/pip install mitsuba==3.9.1 numpy; the scalar_rgb variant)
# and takes minutes (the 8192-spp reference alone about ten on 2 cores; it is kept in the
# work folder and reused).
#
# Usage: tools/bench/equal-error.sh [--lantern PATH] [--venv DIR] [--spp "16 64 256"]
#                                   [--ref-spp 8192] [--runs 3] [--work DIR] [--scene FILE]
set -euo pipefail

here="$(cd "$(dirname "$0")/../.." && pwd)"
lantern="$here/build/tools/lantern"
venv="${VIRTUAL_ENV:-$here/../venv-mitsuba}"
spps="16 64 256"
ref_spp=8192
runs=3
work="${TMPDIR:-/tmp}/lantern-equal-error"
scene="$here/scenes/cornell-box.json"

while [ $# -gt 0 ]; do
    case "$1" in
        --lantern) lantern="$2"; shift 2 ;;
        --venv) venv="$2"; shift 2 ;;
        --spp) spps="$2"; shift 2 ;;
        --ref-spp) ref_spp="$2"; shift 2 ;;
        --runs) runs="$2"; shift 2 ;;
        --work) work="$2"; shift 2 ;;
        --scene) scene="$2"; shift 2 ;;
        -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
        *) echo "equal-error.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
    esac
done

[ -x "$lantern" ] || { echo "equal-error.sh: no lantern binary at $lantern (--lantern PATH)" >&2; exit 2; }
py="$venv/bin/python3"
"$py" -c "import mitsuba" 2>/dev/null || {
    echo "equal-error.sh: no Mitsuba 3 in $venv (--venv DIR; see the comment at the top)" >&2; exit 2; }
[ "$ref_spp" -ge 32 ] && [ $((ref_spp % 16)) -eq 0 ] || {
    echo "equal-error.sh: --ref-spp must be a multiple of 16, at least 32" >&2; exit 2; }
mkdir -p "$work"
mitsuba="$here/tools/reference/mitsuba_reference.py"
name="$(basename "$scene" .json)"

# The reference: 16 independent Mitsuba passes; reused when it is there.
ref="$work/$name-mitsuba-$ref_spp.exr"
if [ ! -f "$ref" ]; then
    echo "equal-error.sh: rendering the $ref_spp-spp Mitsuba reference (minutes)" >&2
    "$py" "$mitsuba" --passes 16 --spp $((ref_spp / 16)) --out "$work/ref" "$scene" >&2
    mv "$work/ref/$name.exr" "$ref"
fi

# Median of the runs' wall-clock seconds of a command.
time_runs() {
    local times=()
    for _ in $(seq "$runs"); do
        local t0 t1
        t0=$(date +%s.%N)
        "$@" > /dev/null 2>&1 || { echo "equal-error.sh: failed: $*" >&2; exit 1; }
        t1=$(date +%s.%N)
        times+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')")
    done
    printf '%s\n' "${times[@]}" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'
}

rmse() { "$lantern" diff "$1" "$ref" | awk '/^rmse/ {print $2}'; }

echo "| renderer | $(for s in $spps; do printf '%s spp | ' "$s"; done)"
echo "|---|$(for _ in $spps; do printf -- '---|'; done)"
row() { # label, then a function of spp that renders to $out
    local label="$1" fn="$2"
    local line="| $label |"
    for s in $spps; do
        out="$work/$name-$label-$s.exr"
        out="${out// /_}"
        local t
        t=$(time_runs "$fn" "$s" "$out")
        line+=" $(printf '%.2f' "$t") s, RMSE $(printf '%.4f' "$(rmse "$out")") |"
    done
    echo "$line"
}
gpu_mega() { "$lantern" render "$scene" --spp "$1" --kernel mega -o "$2"; }
gpu_wavefront() { "$lantern" render "$scene" --spp "$1" --kernel wavefront -o "$2"; }
embree() { "$lantern" render "$scene" --spp "$1" --backend embree -o "$2"; }
mitsuba_render() {
    local dir="$work/mitsuba-$1"
    "$py" "$mitsuba" --passes 2 --spp $(($1 / 2)) --out "$dir" "$scene" && mv "$dir/$name.exr" "$2"
}
row "Lantern GPU megakernel" gpu_mega
row "Lantern GPU wavefront" gpu_wavefront
row "Lantern --backend embree" embree
row "Mitsuba 3 scalar_rgb" mitsuba_render
echo
echo "Whole-process wall clock, median of $runs runs; RMSE against Mitsuba 3 at $ref_spp spp"
echo "($ref). Machine: $(nproc) cores, $("$lantern" devices 2>/dev/null | head -1)."
