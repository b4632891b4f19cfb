#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, libFuzzer + ASan + UBSan, in
# build-asan, the tree scripts/test_sanitizers.sh shares) and runs each for
# its share of a bounded time from its seed corpus:
#   hbird_scenario_fuzzer  the scenario parser and --set (2/3 of the time),
#                          tests/fuzz/corpus, tests/fuzz/scenario.dict
#   hbird_rig_fuzzer       rig logs, input files, learning states (1/3),
#                          tests/fuzz/rig_corpus, tests/fuzz/rig.dict
# so the stage takes HBIRD_FUZZ_SECONDS in all, as it did with one target.
# Exits non-zero on any finding; the input that caused it is kept in
# build-asan/findings/ and printed. Past findings, tests/fuzz/regressions/
# (scenario) and tests/fuzz/rig_regressions/, are replayed first.
#
# Usage: scripts/fuzz.sh                      fuzz for HBIRD_FUZZ_SECONDS (120)
#        scripts/fuzz.sh FILE...              run these inputs (scenario)
#        HBIRD_FUZZ_TARGET=rig scripts/fuzz.sh FILE...   (rig)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${HBIRD_FUZZ_SECONDS:-120}
jobs=${HBIRD_JOBS:-$(nproc)}

source scripts/lib/configure_sanitized.sh
cmake --build build-asan -j"$jobs" --target hbird_scenario_fuzzer \
  hbird_rig_fuzzer

export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1"
if (($#)); then
  exec "build-asan/hbird_${HBIRD_FUZZ_TARGET:-scenario}_fuzzer" \
    -rss_limit_mb=2048 -timeout=10 "$@"
fi

# fuzz TARGET SECONDS CORPUS DICT REGRESSIONS
fuzz() {
  local fuzzer=build-asan/hbird_$1_fuzzer time=$2 corpus=$3 dict=$4 past=$5
  # Inputs that once were findings must pass first.
  for input in "$past"/*; do
    [[ -f $input ]] || continue
    "$fuzzer" -rss_limit_mb=2048 -timeout=10 "$input" >/dev/null 2>&1 || {
      echo "fuzz: FINDING: regression input $input fails; see it with" \
        "HBIRD_FUZZ_TARGET=$1 scripts/fuzz.sh $input" >&2
      exit 1
    }
  done
  # New inputs go to a scratch corpus; the checked-in seeds are only read.
  local work
  work=$(mktemp -d)
  local status=0
  # A fixed seed (HBIRD_FUZZ_SEED) makes a CI run repeatable.
  "$fuzzer" -seed="${HBIRD_FUZZ_SEED:-1}" -max_total_time="$time" \
    -rss_limit_mb=2048 -timeout=10 \
    -max_len=16384 -dict="$dict" -print_final_stats=1 \
    -artifact_prefix=build-asan/findings/ "$work" "$corpus" || status=$?
  local found
  found=$(find "$work" -type f | wc -l)
  rm -rf -- "$work"
  if ((status != 0)); then
    echo "fuzz: $1: FINDING (exit $status); inputs kept:" >&2
    ls -1 build-asan/findings/ >&2
    echo "fuzz: reproduce with HBIRD_FUZZ_TARGET=$1 scripts/fuzz.sh" \
      "build-asan/findings/FILE" >&2
    exit 1
  fi
  echo "fuzz: $1: no finding in ${time} s ($found new corpus inputs)" >&2
}

mkdir -p build-asan/findings
rig_seconds=$((seconds / 3))
fuzz scenario $((seconds - rig_seconds)) tests/fuzz/corpus \
  tests/fuzz/scenario.dict tests/fuzz/regressions
fuzz rig "$rig_seconds" tests/fuzz/rig_corpus tests/fuzz/rig.dict \
  tests/fuzz/rig_regressions
