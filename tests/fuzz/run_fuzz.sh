#!/usr/bin/env bash
# run_fuzz.sh CLANGXX BUILD_DIR TARGET SECONDS
# Builds the libFuzzer targets (clang, -fsanitize=fuzzer,address) in their
# own CMake tree under BUILD_DIR, then fuzzes TARGET for SECONDS from the
# seed corpus. New inputs go to BUILD_DIR/corpus-TARGET (never the source
# tree); a crash leaves its input in BUILD_DIR/artifacts-TARGET/ and fails:
# copy it to tests/fuzz/crashes/TARGET/ once fixed, so the replay keeps it.
set -euo pipefail
clangxx=$1 build=$2 target=$3 seconds=$4
here=$(cd "$(dirname "$0")" && pwd)
cmake -S "$here/libfuzzer" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER="$clangxx" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
cmake --build "$build" --target "fuzz_$target" -j2
mkdir -p "$build/corpus-$target" "$build/artifacts-$target"
"$build/fuzz_$target" -seed=1 -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
  -print_final_stats=1 -artifact_prefix="$build/artifacts-$target/" \
  "$build/corpus-$target" "$here/corpus/$target" "$here/crashes/$target"
