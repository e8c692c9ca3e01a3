#!/usr/bin/env bash
# A second build with AddressSanitizer and UndefinedBehaviorSanitizer (gcc) in build-asan/
# (RelWithDebInfo, -fsanitize=address,undefined -fno-omit-frame-pointer), then the whole ctest
# suite with leak detection on and UBSan stopping at the first report.
# Leaks inside third-party libraries (Mesa's OSMesa, ...) are suppressed by
# src/scripts/lsan.supp; episervo's own code is never suppressed.
#
# Test binaries that cannot run under ASan by design are skipped (SANITIZE_SKIP, space-separated):
# episervo_alloc_tests interposes malloc and operator new to count allocations, which the
# sanitizer runtime owns (it aborts at start-up: "asan_posix.cpp:124 tsd_key_inited").
# They are built with `make -k` (their gtest discovery fails) and left out of ctest; any other
# target that fails to build shows up in ctest as a failing `<target>_NOT_BUILT` test.
#
# Usage: bash src/scripts/ci-sanitize.sh [CTEST ARGS...]   (e.g. -R episervo_io to run a subset)
# Environment: ASAN_BUILD_DIR (default build-asan), SANITIZE_SKIP (default episervo_alloc_tests).
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${ASAN_BUILD_DIR:-build-asan}"
skip="${SANITIZE_SKIP-episervo_alloc_tests}"
# gcc's -fsanitize=undefined leaves out float-cast-overflow (clang's includes it): add it, it
# catches double -> integer conversions of out-of-range values (a step count from duration/dt).
flags="-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer"

# The same options at build time: gtest_discover_tests runs every test binary after linking.
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$PWD/src/scripts/lsan.supp:print_suppressions=0"

start=$(date +%s)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined,float-cast-overflow" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined,float-cast-overflow" \
  -DEPISERVO_BUILD_BENCHMARKS=OFF -DEPISERVO_BUILD_FUZZERS=OFF > "$build.configure.log" 2>&1 ||
  { cat "$build.configure.log" >&2; exit 1; }
build_status=0
cmake --build "$build" -j"$(nproc)" -- -k || build_status=$?
built=$(date +%s)
echo "ci-sanitize: built in $((built - start)) s (status $build_status; skipped: ${skip:-none})"
# A binary whose gtest discovery failed is one ctest entry, `<target>_NOT_BUILT`.
exclude=()
if [ -n "$skip" ]; then
  regex=""
  for target in $skip; do regex="${regex:+$regex|}^${target}_NOT_BUILT\$"; done
  exclude=(-E "$regex")
fi
status=0
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 1500 "${exclude[@]}" "$@" || status=$?
echo "ci-sanitize: tests in $(($(date +%s) - built)) s, total $(($(date +%s) - start)) s"
exit $status
