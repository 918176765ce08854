#!/usr/bin/env bash
# The sanitizer CI stage: builds Adit with AddressSanitizer and
# UndefinedBehaviorSanitizer into build-sanitize/ (every target and plugin,
# without the benchmarks, which have no tests) and runs the test suite there.
# It fails on any sanitizer report, whether or not the test that made it
# noticed: ASan and LeakSanitizer reports go to files under
# build-sanitize/sanitizer-reports/, UBSan reports (GCC's UBSan beside ASan
# writes to stderr only) are found in CTest's log of every test's output;
# all are listed at the end. Neither sanitizer recovers: the process aborts.
# Third-party allocations kept until exit are listed in
# tools/sanitizer-suppressions/lsan.txt, each with its reason.
# Packages come from tools/setup.sh; run that first on a fresh machine.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build_dir=$(realpath -m "${ADIT_SANITIZE_BUILD_DIR:-build-sanitize}")
# ADIT_SANITIZE_JOBS: build and test jobs (default: every core), e.g. 1 on
# a machine other work shares.
jobs=${ADIT_SANITIZE_JOBS:-$(nproc)}
started=$SECONDS
# -O1 -g1: sanitized code needs no full optimisation, and line tables are
# enough for the reports; both keep the build within the CI time.
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DADIT_SANITIZERS=address,undefined -DADIT_BUILD_BENCHMARKS=OFF
cmake --build "$build_dir" --parallel "$jobs"
built=$SECONDS

# Mesa's drivers stay loaded until exit (see keep_gl_drivers_loaded.c): an
# unloaded driver turns its until-exit state into leaks of "<unknown module>".
keep_drivers=$build_dir/keep_gl_drivers_loaded.so
"${CC:-cc}" -shared -fPIC -O2 -Wall -Wextra -o "$keep_drivers" \
  tools/sanitizer-suppressions/keep_gl_drivers_loaded.c
export LD_PRELOAD=$keep_drivers${LD_PRELOAD:+:$LD_PRELOAD}

reports=$build_dir/sanitizer-reports
rm -rf "$reports"
mkdir -p "$reports"
# verify_asan_link_order=0: the preloaded library above comes before the ASan
# runtime, which still intercepts malloc first (the library defines none).
# handle_segv/sigbus/sigfpe=0: a crash stays the signal it is (Adit names a
# crashing plugin by its signal, and the faulty-plugin tests expect it);
# ASan's own checks do not depend on these handlers.
# abort_on_error for UBSan too: its default exit code, 1, is what a test
# expecting a refusal wants to see.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:verify_asan_link_order=0:handle_segv=0:handle_sigbus=0:handle_sigfpe=0:log_path=$reports/asan:log_exe_name=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:abort_on_error=1"
export LSAN_OPTIONS="suppressions=$root/tools/sanitizer-suppressions/lsan.txt:print_suppressions=0"
# No run keeps results beside the bundled examples (as in tools/run-tests.sh).
export ADIT_KEPT_RESULTS=off

cd "$build_dir"
# Sanitized code runs a few times slower: a longer per-test limit.
# The libFuzzer runs (fuzz_run_*) are left out: their fuzzers carry
# AddressSanitizer and UndefinedBehaviorSanitizer of their own in every
# build, and replaying their corpora (fuzz_replay_*) stays in.
status=0
ctest --output-on-failure --timeout 1800 -j "$jobs" ${ADIT_SANITIZE_CTEST_ARGS:--E ^fuzz_run_} || status=$?
tested=$SECONDS

found=0
for report in "$reports"/asan.*; do
  [ -e "$report" ] || break
  found=$((found + 1))
  echo "=== sanitizer report $(basename "$report")"
  cat "$report"
done
ubsan=$(grep -c ': runtime error: ' Testing/Temporary/LastTest.log || true)
if [ "$ubsan" -gt 0 ]; then
  found=$((found + ubsan))
  echo "=== UndefinedBehaviorSanitizer reports (Testing/Temporary/LastTest.log)"
  grep -B1 -A12 ': runtime error: ' Testing/Temporary/LastTest.log
fi

echo "sanitizer stage: build $((built - started)) s, tests $((tested - built)) s, total $((tested - started)) s"
if [ "$found" -gt 0 ]; then
  echo "sanitizer stage: $found sanitizer report(s), listed above (files in $reports)" >&2
  exit 1
fi
exit "$status"
