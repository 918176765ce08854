#!/usr/bin/env bash
# Builds Adit with AddressSanitizer and UndefinedBehaviorSanitizer into
# build-sanitize/ (every target, plugins included) and runs the test suite
# there. Any sanitizer report fails the test that made it: UBSan does not
# recover, and ASan reports leaks at exit (third-party leaks at exit are
# listed in tools/sanitizer-suppressions/lsan.txt, each with its reason).
# Packages come from tools/setup.sh; run that first on a fresh machine.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build_dir=${ADIT_SANITIZE_BUILD_DIR:-build-sanitize}
# -O1 -g1: sanitized code needs no full optimisation, and line tables are
# enough for the reports; both keep the build within the CI time.
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DADIT_SANITIZERS=address,undefined
cmake --build "$build_dir" --parallel "$(nproc)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$root/tools/sanitizer-suppressions/lsan.txt:print_suppressions=0"
cd "$build_dir"
# Sanitized code runs a few times slower: a longer per-test limit.
# The libFuzzer runs (fuzz_run_*) are left out: their fuzzers carry
# AddressSanitizer and UndefinedBehaviorSanitizer of their own in every
# build, and replaying their corpora (fuzz_replay_*) stays in.
ctest --output-on-failure --timeout 1800 -j "$(nproc)" ${ADIT_SANITIZE_CTEST_ARGS:--E ^fuzz_run_}
