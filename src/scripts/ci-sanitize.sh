#!/usr/bin/env bash
# A second build with AddressSanitizer and UndefinedBehaviorSanitizer (gcc) in build-asan/
# (RelWithDebInfo, -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
# -fno-omit-frame-pointer), then the tests of the chosen suites (ctest labels: unit, the whole
# of tests/unit; integration; render) with leak detection on. Any ASan, LSan or UBSan report
# fails the test that produced it (UBSan is fatal: -fno-sanitize-recover=all, halt_on_error=1),
# and a test binary that fails to build fails the script.
# Leaks inside third-party libraries (Mesa's OSMesa, ...) are suppressed by
# src/scripts/lsan.supp; episervo's own code is never suppressed.
#
# Only the suites' binaries are built (targets episervo_<suite>_suite, tests/CMakeLists.txt);
# SANITIZE_SUITES=all builds everything and runs the whole ctest suite.
# episervo_alloc_tests runs too: under ASan it counts through the sanitizer's allocation hook
# instead of replacing malloc and operator new (tests/unit/alloc/test_alloc.cpp).
#
# Usage: bash src/scripts/ci-sanitize.sh [CTEST ARGS...]   (e.g. -R episervo_io to run a subset)
# Environment: SANITIZE_SUITES (default "unit"; space-separated labels, or "all"),
#              ASAN_BUILD_DIR (default build-asan).
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${ASAN_BUILD_DIR:-build-asan}"
suites="${SANITIZE_SUITES:-unit}"
# gcc's -fsanitize=undefined leaves out float-cast-overflow (clang's includes it): add it, it
# catches double -> integer conversions of out-of-range values (a step count from duration/dt).
sanitizers="-fsanitize=address,undefined,float-cast-overflow"
flags="$sanitizers -fno-sanitize-recover=all -fno-omit-frame-pointer"

# The same options at build time: gtest_discover_tests runs every test binary after linking.
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$PWD/src/scripts/lsan.supp:print_suppressions=0"

targets=()
labels=()
if [ "$suites" != all ]; then
  for suite in $suites; do
    targets+=(--target "episervo_${suite}_suite")
    labels+=("$suite")
  done
fi
label_args=()
if [ ${#labels[@]} -gt 0 ]; then
  label_regex="^($(IFS='|'; echo "${labels[*]}"))\$"
  label_args=(-L "$label_regex")
fi

start=$(date +%s)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="$sanitizers" -DCMAKE_SHARED_LINKER_FLAGS="$sanitizers" \
  -DEPISERVO_BUILD_BENCHMARKS=OFF -DEPISERVO_BUILD_FUZZERS=OFF > "$build.configure.log" 2>&1 ||
  { cat "$build.configure.log" >&2; exit 1; }
build_status=0
cmake --build "$build" -j"$(nproc)" "${targets[@]}" -- -k || build_status=$?
built=$(date +%s)
echo "ci-sanitize: suites: $suites; built in $((built - start)) s (status $build_status)"
# A binary whose build or gtest discovery failed is one failing ctest entry, `<target>_NOT_BUILT`
# (it carries its directory's label).
status=0
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" "${label_args[@]}" "$@" || status=$?
echo "ci-sanitize: tests in $(($(date +%s) - built)) s, total $(($(date +%s) - start)) s"
if [ "$build_status" -ne 0 ]; then
  echo "ci-sanitize: the build failed (status $build_status)" >&2
  exit 1
fi
exit $status
