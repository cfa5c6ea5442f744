#!/usr/bin/env bash
# Builds fuzz targets with clang, AddressSanitizer and coverage instrumentation in their own
# build directory: the one build step of tools/fuzz-smoke.sh and tools/fuzz-long.sh.
# Usage: tools/fuzz-build.sh BUILD_DIR LOG_TAG TARGET...   (targets without "fuzz_")
# Logs go to BUILD_DIR/LOG_TAG-configure.log and -build.log; on failure their end is shown.
set -euo pipefail
cd "$(dirname "$0")/.."
build=$1
tag=$2
shift 2
if ! command -v clang++ >/dev/null 2>&1; then
  echo "$tag: clang++ is missing (tools/setup.sh installs clang and libfuzzer-14-dev)" >&2
  exit 1
fi
mkdir -p "$build"
generator=()
command -v ninja >/dev/null 2>&1 && [ ! -f "$build/CMakeCache.txt" ] && generator=(-G Ninja)
CC=clang CXX=clang++ cmake -S . -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLANTERN_FUZZ=ON -DLANTERN_BUILD_TESTS=OFF >"$build/$tag-configure.log" 2>&1 ||
  { cat "$build/$tag-configure.log" >&2; exit 1; }
targets=("$@")
cmake --build "$build" -j"$(nproc)" --target "${targets[@]/#/fuzz_}" >"$build/$tag-build.log" 2>&1 ||
  { tail -50 "$build/$tag-build.log" >&2; exit 1; }
