#!/usr/bin/env bash
# The readers and the bad-input tests under AddressSanitizer and UndefinedBehaviorSanitizer,
# part of CI (.ci/run): scene JSON, glTF, textures, EXR (the inputs of merge, assemble and
# diff), and the CLI's malformed-input tests, which run a sanitized `lantern`. A read past a
# buffer, a use after free or undefined behaviour ends the test with the sanitizer's report,
# and the check fails. Leak reports are off: the Vulkan driver and TBB keep allocations to
# the end of the process on purpose (the fuzz targets check our readers for leaks).
# Usage: tools/sanitize-check.sh [BUILD_DIR]   (default: build-sanitize)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-sanitize}
generator=()
command -v ninja >/dev/null 2>&1 && [ ! -f "$build/CMakeCache.txt" ] && generator=(-G Ninja)
mkdir -p "$build"
cmake -S . -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLANTERN_SANITIZE=ON \
  >"$build/sanitize-configure.log" 2>&1 || { cat "$build/sanitize-configure.log" >&2; exit 1; }
cmake --build "$build" -j"$(nproc)" --target test_scene test_io test_cli lantern \
  >"$build/sanitize-build.log" 2>&1 || { tail -50 "$build/sanitize-build.log" >&2; exit 1; }
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" \
  -R '^(scene|io)/|^cli/cli: (malformed|absurd|bad)'
