#!/usr/bin/env bash
# Builds the scenario-parser fuzzer (clang, libFuzzer + ASan + UBSan, in
# build-asan, the tree scripts/test_sanitizers.sh shares) and runs it for a
# bounded time from the seed corpus
# tests/fuzz/corpus, with the dictionary tests/fuzz/scenario.dict. Exits
# non-zero on any finding; the input that caused it is kept in
# build-asan/findings/ and printed. Past findings, tests/fuzz/regressions/,
# are replayed first.
#
# Usage: scripts/fuzz.sh              fuzz for HBIRD_FUZZ_SECONDS (default 120)
#        scripts/fuzz.sh FILE...      run only these inputs (reproduce a finding)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${HBIRD_FUZZ_SECONDS:-120}
jobs=${HBIRD_JOBS:-$(nproc)}
fuzzer=build-asan/hbird_scenario_fuzzer

source scripts/lib/configure_sanitized.sh
cmake --build build-asan -j"$jobs" --target hbird_scenario_fuzzer

export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1"
if (($#)); then
  exec "$fuzzer" -rss_limit_mb=2048 -timeout=10 "$@"
fi

# Inputs that once were findings (tests/fuzz/regressions/) must pass first.
for input in tests/fuzz/regressions/*; do
  [[ -f $input ]] || continue
  "$fuzzer" -rss_limit_mb=2048 -timeout=10 "$input" >/dev/null 2>&1 || {
    echo "fuzz: FINDING: regression input $input fails;" \
      "see it with scripts/fuzz.sh $input" >&2
    exit 1
  }
done

# New inputs go to a scratch corpus; the checked-in seeds are only read.
work=$(mktemp -d)
trap 'rm -rf -- "$work"' EXIT
mkdir -p build-asan/findings
status=0
# A fixed seed (HBIRD_FUZZ_SEED) makes a CI run repeatable.
"$fuzzer" -seed="${HBIRD_FUZZ_SEED:-1}" -max_total_time="$seconds" \
  -rss_limit_mb=2048 -timeout=10 \
  -max_len=16384 -dict=tests/fuzz/scenario.dict -print_final_stats=1 \
  -artifact_prefix=build-asan/findings/ "$work" tests/fuzz/corpus || status=$?
if ((status != 0)); then
  echo "fuzz: FINDING (exit $status); inputs kept:" >&2
  ls -1 build-asan/findings/ >&2
  echo "fuzz: reproduce with scripts/fuzz.sh build-asan/findings/FILE" >&2
  exit 1
fi
echo "fuzz: no finding in ${seconds} s ($(find "$work" -type f | wc -l) new corpus inputs)" >&2
