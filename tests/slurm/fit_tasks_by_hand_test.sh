#!/usr/bin/env bash
# The job scripts `hbird fit --emit-slurm` writes, run by hand as Slurm
# would run them (SLURM_ARRAY_TASK_ID set per task, no cluster needed): every
# start, then every bootstrap replica, then the merge give a fit.json,
# residuals.csv and fitted.yaml byte-identical to one `hbird fit -j 1`
# process; submit.sh is valid bash. The fit is tiny (one parameter, 2
# starts, 2 replicas of a 4-trial campaign of 2 s): a few seconds.
#
# Usage: fit_tasks_by_hand_test.sh HBIRD_EXECUTABLE SOURCE_DIR
set -euo pipefail

hbird=$(realpath -e -- "$1")
source_dir=$(realpath -e -- "$2")
fail() { echo "fit_tasks_by_hand_test: FAIL: $*" >&2; exit 1; }

tmp=$(mktemp -d /tmp/hbird-fit-tasks-test.XXXXXX)
trap 'rm -rf -- "$tmp"' EXIT
# A space and a quote in the path: the scripts must quote it.
work="$tmp/a fit's dir"
mkdir -p -- "$work"
cat >"$work/measured.csv" <<'CSV'
trial,error_2norm_pitch_rad
1,0.05
2,0.031
3,0.021
4,0.016
CSV
cat >"$work/fit.yaml" <<YAML
name: fit_tasks_by_hand
trials: 4
plant: {model_file: $source_dir/models/hummingbird_stand.xml}
timing: {sample_period_s: 0.02, trial_length_s: 2.0}
reference:
  roll: {type: sine, amplitude_rad: 0.05, start_s: 0.2, period_s: 1.6}
  pitch: {type: sine, amplitude_rad: 0.05, start_s: 0.2, period_s: 1.6}
feedback: {enabled: true, kp_nm_per_rad: [0.2, 0.2, 0.2], kd_nms_per_rad: [0.065, 0.065, 0.085]}
controller_model: {source: analytic}
law: {name: norm-optimal, settings: {q: 1.0, r: 1.0, solver: 1}}
fit:
  parameters:
    law.settings.r: {range: [0.05, 5], log: true}
  target: {csv: measured.csv, channel: pitch, relative_uncertainty: 0.02}
  optimiser: {algorithm: bobyqa, max_evaluations: 5, seed: 2, starts: 2}
  bootstrap: {replicas: 2, max_evaluations: 4}
YAML

"$hbird" fit "$work/fit.yaml" --out "$work/one" -q -j 1 >/dev/null ||
  fail "hbird fit -j 1"
"$hbird" fit "$work/fit.yaml" --out "$work/array" --emit-slurm -j 2 \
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
