#include "hbird/fit/fit_slurm_script.h"

#include <fmt/format.h>

#include <filesystem>

#include "hbird/base/atomic_file.h"
#include "hbird/base/shell_quote.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;

// The hbird fit command line every script shares (without --task and the
// merge's options), quoted.
std::string FitCommandLine(const FitSlurmJob& job) {
  std::vector<std::string> words = {job.hbird, "fit", job.fit_file};
  for (const std::string& o : job.overrides) {
    words.push_back("--set");
    words.push_back(o);
  }
  if (!job.holdout_trials.empty()) {
    std::string trials;
    for (const int t : job.holdout_trials) {
      trials += (trials.empty() ? "" : ",") + std::to_string(t);
    }
    words.push_back("--holdout-trials");
    words.push_back(trials);
  }
  if (job.allow_underdetermined) words.push_back("--allow-underdetermined");
  words.push_back("--out");
  words.push_back(job.directory);
  words.push_back("-q");
  return ShellCommand(words);
}

// sbatch expands %-patterns in --output; a literal % is written %%.
std::string SbatchPattern(const std::string& path) {
  std::string out;
  for (const char c : path) {
    out += c;
    if (c == '%') out += '%';
  }
  return out;
}

}  // namespace

FitSlurmScripts FitSlurmScriptsOf(const FitSlurmJob& job) {
  const std::string command = FitCommandLine(job);
  FitSlurmScripts scripts;
  scripts.task = fmt::format(
      R"sh(#!/usr/bin/env bash
# One task of a fit's Slurm array, written by hbird fit --emit-slurm:
# start or bootstrap replica number $SLURM_ARRAY_TASK_ID, its outcome in
# fit_tasks/ of the fit's directory. Submitted by submit.sh; a failed task
# is resubmitted alone with sbatch --array=I fit_task.sbatch KIND.
#SBATCH --job-name=hbird-fit
#SBATCH --cpus-per-task=1
set -euo pipefail
if (($# != 1)) || [[ $1 != start && $1 != replica ]]; then
  echo "fit_task.sbatch: expected one argument, start or replica" >&2
  exit 1
fi
task=${{SLURM_ARRAY_TASK_ID:?fit_task.sbatch: not an array task (submit with submit.sh)}}
exec {} --task "$1:$task"
)sh",
      command);
  scripts.merge = fmt::format(
      R"sh(#!/usr/bin/env bash
# The merge of a fit's Slurm array, written by hbird fit --emit-slurm: reads
# every task's outcome, runs the range ends and the Jacobian, and writes
# fit.json, residuals.csv and fitted.yaml as hbird fit -j N would.
#SBATCH --job-name=hbird-fit-merge
set -euo pipefail
exec {} -j "${{SLURM_CPUS_PER_TASK:-1}}" --merge-tasks
)sh",
      command);
  const std::string logs =
      (fs::path(job.directory) / "slurm" / "logs").string();
  std::string replicas;
  if (job.replicas > 0) {
    replicas = fmt::format(
        R"sh(replicas=$(sbatch --parsable --job-name=hbird-fit-replicas \
  --array=1-{} --dependency="afterok:$starts" --kill-on-invalid-dep=yes \
  --output={}/replica_%a.log "$here/fit_task.sbatch" replica)
replicas=${{replicas%%;*}}
last=$replicas
echo "replicas $replicas"
)sh",
        job.replicas, ShellQuote(SbatchPattern(logs)));
  }
  scripts.submit = fmt::format(
      R"sh(#!/usr/bin/env bash
# Submits a fit to Slurm, written by hbird fit --emit-slurm: {} start(s) as
# one array, then {} bootstrap replica(s) as a second array once every start
# has succeeded (a replica starts from their optimum), then the merge.
# An afterok that can no longer be met (a task failed) cancels what waits on
# it; resubmit the failed task (sbatch --array=I fit_task.sbatch KIND) and
# then what followed it. Cluster options (partition, account, time limit)
# go through sbatch's environment: SBATCH_PARTITION, SBATCH_ACCOUNT,
# SBATCH_TIMELIMIT. Prints the job ids.
set -euo pipefail
here=$(cd "$(dirname "${{BASH_SOURCE[0]}}")" && pwd)
if ! command -v sbatch >/dev/null; then
  echo "submit.sh: sbatch not found (is this a Slurm login node?)" >&2
  exit 1
fi
mkdir -p -- {}
starts=$(sbatch --parsable --job-name=hbird-fit-starts --array=1-{} \
  --output={}/start_%a.log "$here/fit_task.sbatch" start)
starts=${{starts%%;*}}  # "id;cluster" on multi-cluster sites
last=$starts
echo "starts $starts"
{}merge=$(sbatch --parsable --job-name=hbird-fit-merge \
  --dependency="afterok:$last" --kill-on-invalid-dep=yes \
  --cpus-per-task={} --output={}/merge_%j.log "$here/fit_merge.sbatch")
echo "merge ${{merge%%;*}}"
)sh",
      job.starts, job.replicas, ShellQuote(logs), job.starts,
      ShellQuote(SbatchPattern(logs)), replicas, job.merge_cpus,
      ShellQuote(SbatchPattern(logs)));
  return scripts;
}

std::string WriteFitSlurmScripts(const FitSlurmJob& job) {
  const fs::path dir = fs::path(job.directory) / "slurm";
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) {
    throw OutputError(
        fmt::format("cannot create '{}': {}", dir.string(), error.message()));
  }
  const FitSlurmScripts scripts = FitSlurmScriptsOf(job);
  const std::pair<const char*, const std::string*> files[] = {
      {"fit_task.sbatch", &scripts.task},
      {"fit_merge.sbatch", &scripts.merge},
      {"submit.sh", &scripts.submit}};
  for (const auto& [name, text] : files) {
    const fs::path path = dir / name;
    WriteFileAtomically(path.string(), *text);
    fs::permissions(
        path,
        fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
        fs::perm_options::add, error);
    if (error) {
      throw OutputError(fmt::format("cannot make '{}' executable: {}",
                                    path.string(), error.message()));
    }
  }
  return (dir / "submit.sh").string();
}

}  // namespace hbird
