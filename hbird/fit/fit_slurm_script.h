// `hbird fit --emit-slurm`: the job scripts that run a fit's starts and
// bootstrap replicas as Slurm array tasks (fit_tasks.h) and merge them,
// written into DIRECTORY/slurm/:
//   fit_task.sbatch   one task: `hbird fit ... --task
//   KIND:$SLURM_ARRAY_TASK_ID` fit_merge.sbatch  `hbird fit ... --merge-tasks
//   -j $SLURM_CPUS_PER_TASK` submit.sh         sbatch: the starts' array; the
//   replicas' array once
//                     every start succeeded (afterok); the merge after them
// Every path and --set value is shell-quoted (shell_quote.h): nothing a user
// typed is read by the shell as code.
#ifndef HBIRD_FIT_FIT_SLURM_SCRIPT_H_
#define HBIRD_FIT_FIT_SLURM_SCRIPT_H_

#include <string>
#include <vector>

namespace hbird {

struct FitSlurmJob {
  std::string hbird;                   // the executable, absolute
  std::string fit_file;                // absolute
  std::vector<std::string> overrides;  // --set
  std::vector<int> holdout_trials;     // --holdout-trials
  bool allow_underdetermined = false;
  std::string directory;  // the fit's output directory, absolute
  int starts = 1;
  int replicas = 0;
  int merge_cpus = 1;  // the merge's -j (range ends and Jacobian)
};

// The three scripts' text, in the order of the header comment.
struct FitSlurmScripts {
  std::string task, merge, submit;
};
FitSlurmScripts FitSlurmScriptsOf(const FitSlurmJob& job);

// Writes them (atomically, executable) and returns submit.sh's path.
// Throws OutputError.
std::string WriteFitSlurmScripts(const FitSlurmJob& job);

}  // namespace hbird

#endif  // HBIRD_FIT_FIT_SLURM_SCRIPT_H_
