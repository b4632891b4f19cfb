#!/usr/bin/env bash
# The job scripts `hbird fit --emit-slurm` writes, run by hand as Slurm
# would run them (SLURM_ARRAY_TASK_ID set per task, no cluster needed): every
# start, then every bootstrap replica, then the merge give a fit.json,
# residuals.csv and fitted.yaml byte-identical to one `hbird fit -j 1`
# process; submit.sh is valid bash. The fit is tests/slurm/slurm_fit.yaml
# (one parameter, 2 starts, 2 replicas): a few seconds.
#
# Usage: fit_tasks_by_hand_test.sh HBIRD_EXECUTABLE SOURCE_DIR
set -euo pipefail

hbird=$(realpath -e -- "$1")
source_dir=$(realpath -e -- "$2")
fail() { echo "fit_tasks_by_hand_test: FAIL: $*" >&2; exit 1; }

tmp=$(mktemp -d /tmp/hbird-fit-tasks-test.XXXXXX)
trap 'rm -rf -- "$tmp"' EXIT
# A space and a quote in the output path: the scripts must quote it.
work="$tmp/a fit's dir"
mkdir -p -- "$work"
fit_file=$source_dir/tests/slurm/slurm_fit.yaml

"$hbird" fit "$fit_file" --out "$work/one" -q -j 1 >/dev/null ||
  fail "hbird fit -j 1"
"$hbird" fit "$fit_file" --out "$work/array" --emit-slurm -j 2 \
  >"$tmp/emit.txt" || fail "hbird fit --emit-slurm"
grep -q "submit with: bash" "$tmp/emit.txt" || fail "no submit line: $(cat "$tmp/emit.txt")"
slurm=$work/array/slurm
[[ -x $slurm/fit_task.sbatch && -x $slurm/fit_merge.sbatch && -x $slurm/submit.sh ]] ||
  fail "scripts missing or not executable in $slurm"
bash -n "$slurm/submit.sh" || fail "submit.sh is not valid bash"
[[ ! -e $work/array/fit.json ]] || fail "--emit-slurm ran the fit"

# Slurm's order: the starts' array, then the replicas', then the merge.
for task in 2 1; do
  SLURM_ARRAY_TASK_ID=$task bash "$slurm/fit_task.sbatch" start >/dev/null ||
    fail "start task $task"
done
for task in 1 2; do
  SLURM_ARRAY_TASK_ID=$task bash "$slurm/fit_task.sbatch" replica >/dev/null ||
    fail "replica task $task"
done
SLURM_CPUS_PER_TASK=2 bash "$slurm/fit_merge.sbatch" >/dev/null || fail "merge"

for file in fit.json residuals.csv fitted.yaml; do
  cmp -- "$work/one/$file" "$work/array/$file" || fail "$file differs from hbird fit -j 1"
done
grep -q '"bootstrap_replicas"' "$work/array/fit.json" || fail "no replicas in fit.json"
# Outside an array the task script refuses to guess its task.
if bash "$slurm/fit_task.sbatch" start 2>"$tmp/err.txt"; then
  fail "fit_task.sbatch ran without SLURM_ARRAY_TASK_ID"
fi
grep -q "not an array task" "$tmp/err.txt" || fail "unclear refusal: $(cat "$tmp/err.txt")"
echo "fit_tasks_by_hand_test: ok"
