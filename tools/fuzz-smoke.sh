#!/usr/bin/env bash
# A short libFuzzer run of the scene parser, glTF import, the mesh-file readers (OBJ, PLY,
# STL), image-texture decoding, the EXR inputs of merge/assemble/diff and SDF code
# generation through glslang and the Bezier patch reader with its tessellation, part of CI (the
# README's test command runs it before ctest).
# Builds the fuzz targets with clang, AddressSanitizer and coverage instrumentation in their
# own build directory, then fuzzes each for a few seconds from a seed corpus: the scenes
# under scenes/, the test scenes and models under tests/data/scenes/, the images under
# fuzz/seeds/texture/, the generated corpus under fuzz/corpus/<target>/ (fuzz/make_seeds.py),
# and fuzz/regressions/<target>/ (inputs that once crashed a target, kept so they never do
# again); tools/fuzz-seeds.sh gathers them.
# Usage: tools/fuzz-smoke.sh [BUILD_DIR [SECONDS_PER_TARGET]]   (defaults: build-fuzz, 20)
# Exits non-zero when a target crashes, leaks, hangs or runs out of memory; the input that
# did it is kept under BUILD_DIR/fuzz-artifacts/.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-fuzz}
seconds=${2:-20}
# Their long runs are in fuzz/README.md, "Long runs".
targets=(scene_json gltf mesh texture exr sdf bpt)
tools/fuzz-build.sh "$build" fuzz-smoke "${targets[@]}"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
artifacts="$build/fuzz-artifacts"
mkdir -p "$artifacts"
for target in "${targets[@]}"; do
  tools/fuzz-seeds.sh "$target" "$work/$target"
done

if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then export TMPDIR=/dev/shm; fi
# Leaks inside Debian's Assimp on refused files are not ours (fuzz/lsan.supp says why).
export LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
status=0
passed=0
failed=0
for target in "${targets[@]}"; do
  log="$work/$target.log"
  seeds=$(find "$work/$target" -type f | wc -l)
  dict=()
  case $target in scene_json | gltf | sdf) dict=(-dict=fuzz/scene.dict) ;; esac
  # -rss_limit_mb catches inputs that make us allocate without bound; -timeout hangs.
  if "$build/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      "${dict[@]}" -print_final_stats=1 -artifact_prefix="$artifacts/$target-" \
      "$work/$target" >"$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
    cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo '?')
    echo "fuzz-smoke: fuzz_$target: $runs executions from $seeds seeds in ${seconds}s, coverage $cov edges, no crash"
    passed=$((passed + 1))
  else
    echo "fuzz-smoke: fuzz_$target FAILED; its input is under $artifacts/" >&2
    tail -60 "$log" >&2
    status=1
    failed=$((failed + 1))
  fi
done
echo "fuzz-smoke: $passed passed, $failed failed"
exit $status
