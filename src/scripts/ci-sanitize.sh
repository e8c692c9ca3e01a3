#!/usr/bin/env bash
# A second build with AddressSanitizer and UndefinedBehaviorSanitizer (gcc) in build-asan/
# (RelWithDebInfo, -fsanitize=address,undefined -fno-omit-frame-pointer), then the whole ctest
# suite with leak detection on and UBSan stopping at the first report.
# Leaks inside third-party libraries (Mesa's OSMesa, ...) are suppressed by
# src/scripts/lsan.supp; episervo's own code is never suppressed.
#
# Usage: bash src/scripts/ci-sanitize.sh [CTEST ARGS...]   (e.g. -R episervo_io to run a subset)
# Environment: ASAN_BUILD_DIR (default build-asan).
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${ASAN_BUILD_DIR:-build-asan}"
flags="-fsanitize=address,undefined -fno-omit-frame-pointer"

# The same options at build time: gtest_discover_tests runs every test binary after linking.
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$PWD/src/scripts/lsan.supp:print_suppressions=0"

start=$(date +%s)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DEPISERVO_BUILD_BENCHMARKS=OFF -DEPISERVO_BUILD_FUZZERS=OFF > "$build.configure.log" 2>&1 ||
  { cat "$build.configure.log" >&2; exit 1; }
cmake --build "$build" -j"$(nproc)"
built=$(date +%s)
echo "ci-sanitize: built in $((built - start)) s"
status=0
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 1500 "$@" || status=$?
echo "ci-sanitize: tests in $(($(date +%s) - built)) s, total $(($(date +%s) - start)) s"
exit $status
