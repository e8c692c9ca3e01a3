#!/usr/bin/env bash
# Fuzzes the strict loaders: builds the libFuzzer targets of tests/fuzz/ with clang in
# build-fuzz/ (-fsanitize=fuzzer,address,undefined) and runs each for FUZZ_SECONDS (60 s),
# starting from its seed corpus tests/fuzz/corpus/<target>/ and tests/fuzz/regressions/<target>/.
# Fails on a crash, a sanitizer report, a leak, an input that takes more than 10 s or 2 GB,
# or a contract violation of the harness (tests/fuzz/fuzz_harness.h). A failing input is
# left in build-fuzz/fuzz-out/<target>/ (crash-*, timeout-*, leak-*, oom-*): fix the loader,
# then add the input to tests/fuzz/regressions/<target>/ (replayed by ctest, gcc build).
#
# Usage: bash src/scripts/ci-fuzz.sh [TARGET...]     (targets: scenario scene set; default all)
# Environment: FUZZ_SECONDS (default 60), FUZZ_BUILD_DIR (default build-fuzz).
# Needs clang and libclang-rt-14-dev (src/scripts/install-deps.sh installs them).
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds="${FUZZ_SECONDS:-60}"
build="${FUZZ_BUILD_DIR:-build-fuzz}"
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scenario scene set)

if ! command -v clang++ > /dev/null; then
  echo "ci-fuzz: clang++ not found (apt-get install clang libclang-rt-14-dev)" >&2
  exit 1
fi
start=$(date +%s)
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DEPISERVO_BUILD_FUZZERS=ON -DEPISERVO_BUILD_TESTS=OFF -DEPISERVO_BUILD_BENCHMARKS=OFF > "$build.configure.log" 2>&1 ||
  { cat "$build.configure.log" >&2; exit 1; }
cmake --build "$build" -j"$(nproc)" --target episervo_fuzzers
echo "ci-fuzz: built in $(($(date +%s) - start)) s"

out="$build/fuzz-out"
rm -rf "$out"
mkdir -p "$out/tmp"
export TMPDIR="$PWD/$out/tmp"  # the harness's work directory (fuzz_harness.cpp)
failed=()
for target in "${targets[@]}"; do
  mkdir -p "$out/$target/corpus"
  seeds=("tests/fuzz/corpus/$target")
  [ -d "tests/fuzz/regressions/$target" ] && seeds+=("tests/fuzz/regressions/$target")
  t0=$(date +%s)
  # New inputs go to the first directory (in the build tree); the committed seeds are only read.
  if "$build/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
      -dict=tests/fuzz/yaml.dict -artifact_prefix="$out/$target/" -print_final_stats=1 \
      "$out/$target/corpus" "${seeds[@]}" > "$out/$target.log" 2>&1; then
    execs=$(grep -Eo 'stat::number_of_executed_units: *[0-9]+' "$out/$target.log" | grep -Eo '[0-9]+$' || echo '?')
    echo "ci-fuzz: $target: ok, $execs inputs in $(($(date +%s) - t0)) s"
  else
    echo "ci-fuzz: $target: FAILED after $(($(date +%s) - t0)) s; log $out/$target.log; input(s):" >&2
    ls "$out/$target"/crash-* "$out/$target"/leak-* "$out/$target"/timeout-* "$out/$target"/oom-* 2> /dev/null >&2 || true
    grep -E 'ERROR|violation|SUMMARY|#[0-9]+ 0x' "$out/$target.log" | head -40 >&2 || tail -40 "$out/$target.log" >&2
    failed+=("$target")
  fi
done
echo "ci-fuzz: total $(($(date +%s) - start)) s"
if [ ${#failed[@]} -gt 0 ]; then
  echo "ci-fuzz: failed: ${failed[*]}" >&2
  exit 1
fi
