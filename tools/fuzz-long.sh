#!/usr/bin/env bash
# A longer libFuzzer hunt than CI's tools/fuzz-smoke.sh, run by hand (not in CI): builds the
# fuzz targets like fuzz-smoke, fuzzes each for SECONDS from a copy of its seeds
# (tools/fuzz-seeds.sh), prints per target the executions, the final coverage (libFuzzer's
# "cov:") and the crashes, and appends a row per target to the "Long runs" table of
# fuzz/README.md. The committed corpus is left alone unless --merge is given: then the
# inputs the run found that add coverage are minimised into fuzz/corpus/<target>/ with
# libFuzzer's -merge=1 (commit them if they are worth keeping). A run stops at its first
# crash, so "crashes" is 0 or 1; the input is kept under BUILD_DIR/fuzz-artifacts/.
# With --runs N a target stops after N executions (or SECONDS, whichever comes first), and
# the table records the seconds it took. --no-build fuzzes with the binaries already in
# BUILD_DIR/fuzz/ (a copy, say, so that builds in the meantime do not replace them).
# Inputs are written under $TMPDIR, /dev/shm when TMPDIR is unset and /dev/shm exists.
# Usage: tools/fuzz-long.sh [--merge] [--build DIR] [--runs N] [--no-build] SECONDS [TARGET...]
#   TARGET: scene_json, gltf, mesh, texture, exr, sdf, bpt (default: all seven); DIR defaults to build-fuzz.
# Exits non-zero when a target crashes, leaks, hangs or runs out of memory.
set -euo pipefail
cd "$(dirname "$0")/.."
merge=0
build=build-fuzz
runs_limit=()
do_build=1
while [ $# -gt 0 ]; do
  case $1 in
    --merge) merge=1; shift ;;
    --build) build=$2; shift 2 ;;
    --runs)
      [[ ${2:-} =~ ^[0-9]+$ ]] || { echo "fuzz-long: --runs needs a number" >&2; exit 2; }
      runs_limit=(-runs="$2"); shift 2 ;;
    --no-build) do_build=0; shift ;;
    -h | --help) sed -n '2,17p' "$0"; exit 0 ;;
    *) break ;;
  esac
done
if [ $# -lt 1 ] || ! [[ $1 =~ ^[0-9]+$ ]] || [ "$1" -eq 0 ]; then
  echo "usage: tools/fuzz-long.sh [--merge] [--build DIR] [--runs N] [--no-build] SECONDS [TARGET...]" >&2
  exit 2
fi
seconds=$1
shift
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(scene_json gltf mesh texture exr sdf bpt)
for target in "${targets[@]}"; do
  case $target in
    scene_json | gltf | mesh | texture | exr | sdf | bpt) ;;
    *) echo "fuzz-long: unknown target '$target' (scene_json, gltf, mesh, texture, exr, sdf, bpt)" >&2; exit 2 ;;
  esac
done
if [ $do_build -eq 1 ]; then
  tools/fuzz-build.sh "$build" fuzz-long "${targets[@]}"
fi
if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then export TMPDIR=/dev/shm; fi
# Leaks inside Debian's Assimp on refused files are not ours (fuzz/lsan.supp says why).
export LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
artifacts="$build/fuzz-artifacts"
mkdir -p "$artifacts"
readme=fuzz/README.md
today=$(date -u +%Y-%m-%d)
status=0
rows=()
# The inputs a run left that are failures: crashes, leaks, timeouts, out-of-memory. (A
# "slow-unit" input only ran long, which a machine busy with other work makes happen.)
failures() {
  find "$artifacts" -type f \( -name "long-$1-crash-*" -o -name "long-$1-leak-*" \
    -o -name "long-$1-timeout-*" -o -name "long-$1-oom-*" \) | wc -l
}
for target in "${targets[@]}"; do
  corpus="$work/$target"
  tools/fuzz-seeds.sh "$target" "$corpus"
  seeds=$(find "$corpus" -type f | wc -l)
  log="$work/$target.log"
  dict=()
  case $target in scene_json | gltf | sdf) dict=(-dict=fuzz/scene.dict) ;; esac
  before=$(failures "$target")
  echo "fuzz-long: fuzz_$target for ${seconds}s from $seeds seeds"
  result=0
  started=$(date +%s)
  "$build/fuzz/fuzz_$target" -max_total_time="$seconds" "${runs_limit[@]}" -timeout=10 -rss_limit_mb=2048 \
    "${dict[@]}" -print_final_stats=1 -artifact_prefix="$artifacts/long-$target-" \
    "$corpus" >"$log" 2>&1 || result=$?
  took=$(($(date +%s) - started))
  after=$(failures "$target")
  crashes=$((after - before))
  [ $result -ne 0 ] && [ $crashes -eq 0 ] && crashes=1 # failed without leaving an input
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1 || true)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || true)
  runs=${runs:-?}
  cov=${cov:-?}
  echo "fuzz-long: fuzz_$target: $runs executions in ${took}s, coverage $cov edges, $crashes crash(es)"
  if [ $result -ne 0 ]; then
    status=1
    echo "fuzz-long: fuzz_$target FAILED; its input is under $artifacts/" >&2
    tail -60 "$log" >&2
  elif [ $merge -eq 1 ]; then
    mkdir -p "fuzz/corpus/$target"
    n0=$(find "fuzz/corpus/$target" -type f | wc -l)
    "$build/fuzz/fuzz_$target" -merge=1 -timeout=10 -rss_limit_mb=2048 \
      "fuzz/corpus/$target" "$corpus" >"$work/$target-merge.log" 2>&1 ||
      { tail -30 "$work/$target-merge.log" >&2; status=1; }
    n1=$(find "fuzz/corpus/$target" -type f | wc -l)
    echo "fuzz-long: fuzz_$target: merged $((n1 - n0)) new input(s) into fuzz/corpus/$target/"
  fi
  rows+=("| $today | $target | $took | $runs | $cov | $crashes |")
done

# The rows go after the last table row of the "Long runs" section (or start its table).
if [ -f "$readme" ] && grep -q '^## Long runs' "$readme"; then
  printf '%s\n' "${rows[@]}" >"$work/rows"
  awk -v rows="$work/rows" '
    function flush() { while ((getline line < rows) > 0) print line; done = 1 }
    /^## / { if (in_section && !done) { if (!table) print "| date | target | seconds | executions | coverage | crashes |\n| --- | --- | ---: | ---: | ---: | ---: |"; flush() } in_section = ($0 ~ /^## Long runs/) }
    in_section && /^\|/ { table = 1 }
    in_section && table && !/^\|/ && !done { flush() }
    { print }
    END { if (in_section && !done) { if (!table) print "| date | target | seconds | executions | coverage | crashes |\n| --- | --- | ---: | ---: | ---: | ---: |"; flush() } }
  ' "$readme" >"$work/readme" && cp "$work/readme" "$readme"
  echo "fuzz-long: appended ${#rows[@]} row(s) to $readme"
else
  echo "fuzz-long: $readme has no '## Long runs' section; rows not recorded" >&2
fi
exit $status
