#!/usr/bin/env bash
# A short libFuzzer run of the scene parser and of glTF import, part of CI (the README's
# test command runs it after ctest). Builds the fuzz targets with clang, AddressSanitizer
# and coverage instrumentation in their own build directory, then fuzzes each for a few
# seconds from a seed corpus (the scenes under scenes/, the test scenes and models under
# tests/data/scenes/, and fuzz/regressions/: inputs that once crashed).
# Usage: tools/fuzz-smoke.sh [BUILD_DIR [SECONDS_PER_TARGET]]   (defaults: build-fuzz, 25)
# Exits non-zero when a target crashes, leaks, hangs or runs out of memory; the input that
# did it is kept under BUILD_DIR/fuzz-artifacts/.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-fuzz}
seconds=${2:-25}
if ! command -v clang++ >/dev/null 2>&1; then
  echo "fuzz-smoke: clang++ is missing (tools/setup.sh installs clang and libfuzzer-14-dev)" >&2
  exit 1
fi
generator=()
command -v ninja >/dev/null 2>&1 && [ ! -f "$build/CMakeCache.txt" ] && generator=(-G Ninja)
CC=clang CXX=clang++ cmake -S . -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLANTERN_FUZZ=ON -DLANTERN_BUILD_TESTS=OFF >"$build.configure.log" 2>&1 ||
  { cat "$build.configure.log" >&2; exit 1; }
cmake --build "$build" -j"$(nproc)" --target fuzz_scene_json fuzz_gltf >"$build.build.log" 2>&1 ||
  { tail -50 "$build.build.log" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
artifacts="$build/fuzz-artifacts"
mkdir -p "$artifacts" "$work/scene_json" "$work/gltf"
find scenes tests/data/scenes fuzz/regressions/scene_json -name '*.json' -type f \
  -exec cp {} "$work/scene_json/" \; 2>/dev/null || true
find tests/data/scenes fuzz/regressions/gltf \( -name '*.gltf' -o -name '*.glb' -o -name 'crash-*' \) \
  -type f -exec cp {} "$work/gltf/" \; 2>/dev/null || true
cp fuzz/regressions/scene_json/crash-* "$work/scene_json/" 2>/dev/null || true

status=0
for target in scene_json gltf; do
  log="$work/$target.log"
  seeds=$(find "$work/$target" -type f | wc -l)
  # -rss_limit_mb catches inputs that make us allocate without bound; -timeout hangs.
  if "$build/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -dict=fuzz/scene.dict -print_final_stats=1 -artifact_prefix="$artifacts/$target-" \
      "$work/$target" >"$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
    cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo '?')
    echo "fuzz-smoke: fuzz_$target: $runs executions from $seeds seeds in ${seconds}s, coverage $cov edges, no crash"
  else
    echo "fuzz-smoke: fuzz_$target FAILED; its input is under $artifacts/" >&2
    tail -60 "$log" >&2
    status=1
  fi
done
exit $status
