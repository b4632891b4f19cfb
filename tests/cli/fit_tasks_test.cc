// `hbird fit` as separate processes (fit_tasks.h): every start and
// bootstrap replica run alone with --task, then --merge-tasks, gives a
// fit.json byte-identical to the fit run on one thread; a missing task, a
// task file of another fit and a malformed --task are one-line input
// errors; the emitted Slurm scripts quote what the user typed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "hbird/base/exit_code.h"
#include "hbird/cli/fit_command.h"
#include "hbird/fit/fit_slurm_script.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/trial/campaign.h"
#include "tests/support/file_text.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

namespace fs = std::filesystem;

// One parameter, two starts, two replicas, small budgets: 22 campaigns of
// 4 trials of 2 s a fit.
class FitTasksTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string base =
        testing::TinyCampaignYaml("fit_tasks", 4) +
        "law: {name: norm-optimal, settings: {q: 1.0, r: 1.0, solver: 1}}\n";
    const Scenario truth =
        ParseScenario(base, (dir_ / "truth.yaml").string(),
                      testing::BuiltinLaws(), {"law.settings.r=0.5"});
    const CampaignResult made = RunCampaign(truth, testing::BuiltinLaws());
    std::ofstream csv(dir_ / "made.csv");
    csv << "trial,error_2norm_pitch_rad\n";
    csv.precision(17);
    for (const TrialMetrics& m : made.trials) {
      csv << m.trial << "," << m.error_2norm[1] << "\n";
    }
    std::ofstream(file_) << base << R"(fit:
  parameters:
    law.settings.r: {range: [0.05, 5], log: true}
  target: {csv: made.csv, channel: pitch, relative_uncertainty: 0.02}
  optimiser: {algorithm: bobyqa, max_evaluations: 5, seed: 4, starts: 2}
  bootstrap: {replicas: 2, max_evaluations: 4}
)";
  }

  int Fit(FitOptions options, const fs::path& out) {
    options.file = file_;
    options.output_directory = out.string();
    options.quiet = true;
    out_.str("");
    err_.str("");
    return FitCommand(options, testing::BuiltinLaws(), out_, err_);
  }
  int Task(const std::string& task, const fs::path& out) {
    FitOptions options;
    options.task = task;
    return Fit(options, out);
  }

  testing::TemporaryDirectory temp_dir_{"hbird_fit_tasks_"};
  const fs::path dir_ = temp_dir_.path();
  const std::string file_ = (dir_ / "fit.yaml").string();
  std::ostringstream out_, err_;
};

TEST_F(FitTasksTest, TasksRunApartThenMergedGiveTheSameFitJson) {
  ASSERT_EQ(Fit(FitOptions{}, dir_ / "threads"), kExitOk) << err_.str();
  const fs::path apart = dir_ / "apart";
  // Replicas first would start from no optimum: refused, naming the start.
  EXPECT_EQ(Task("replica:1", apart), kExitBadInput);
  EXPECT_THAT(err_.str(), HasSubstr("start_001.json': missing: run --task "
                                    "start:1 first"));
  // In any order: each task's file is its own.
  for (const char* task : {"start:2", "start:1", "replica:2", "replica:1"}) {
    ASSERT_EQ(Task(task, apart), kExitOk) << task << ": " << err_.str();
  }
  FitOptions merge;
  merge.merge_tasks = true;
  merge.workers = 2;  // the merge's own campaigns on two threads
  ASSERT_EQ(Fit(merge, apart), kExitOk) << err_.str();
  const std::string threads = testing::FileText(dir_ / "threads" / "fit.json");
  EXPECT_THAT(threads, HasSubstr("\"bootstrap_replicas\""));
  EXPECT_EQ(testing::FileText(apart / "fit.json"), threads);
  EXPECT_EQ(testing::FileText(apart / "residuals.csv"),
            testing::FileText(dir_ / "threads" / "residuals.csv"));
  EXPECT_EQ(testing::FileText(apart / "fitted.yaml"),
            testing::FileText(dir_ / "threads" / "fitted.yaml"));
}

TEST_F(FitTasksTest, TaskFilesOfAnotherFitAndBadTaskWordsAreRefused) {
  const fs::path out = dir_ / "mixed";
  ASSERT_EQ(Task("start:1", out), kExitOk) << err_.str();
  FitOptions other;  // the same file with another --set: another fit
  other.overrides = {"law.settings.q=2.0"};
  other.task = "start:2";
  ASSERT_EQ(Fit(other, out), kExitOk) << err_.str();
  FitOptions merge;
  merge.merge_tasks = true;
  EXPECT_EQ(Fit(merge, out), kExitBadInput);
  EXPECT_THAT(err_.str(), HasSubstr("start_002.json': written by another fit"));
  EXPECT_FALSE(fs::exists(out / "fit.json"));

  for (const char* word :
       {"start:3", "start:0", "replica", "end:1", "start:1x"}) {
    EXPECT_EQ(Task(word, out), kExitBadInput) << word;
    EXPECT_THAT(err_.str(),
                HasSubstr("--task: expected start:I (I in 1..2) or replica:I "
                          "(I in 1..2), got '" +
                          std::string(word) + "'"));
  }
  FitOptions both;
  both.task = "start:1";
  both.merge_tasks = true;
  EXPECT_EQ(Fit(both, out), kExitBadInput);
  EXPECT_THAT(err_.str(), HasSubstr("expected at most one"));
}

TEST(FitSlurmScriptTest, QuotesWhatTheUserTypedAndChainsTheArrays) {
  FitSlurmJob job;
  job.hbird = "/opt/hbird/bin/hbird";
  job.fit_file = "/data/my fit's $(file).yaml";
  job.overrides = {"law.settings.r=`reboot`"};
  job.directory = "/runs/100%";
  job.starts = 4;
  job.replicas = 8;
  job.merge_cpus = 2;
  const FitSlurmScripts scripts = FitSlurmScriptsOf(job);
  EXPECT_THAT(scripts.task,
              HasSubstr("exec /opt/hbird/bin/hbird fit '/data/my fit'\\''s "
                        "$(file).yaml' --set 'law.settings.r=`reboot`' --out "
                        "/runs/100% -q --task \"$1:$task\""));
  EXPECT_THAT(scripts.merge, HasSubstr("--merge-tasks"));
  EXPECT_THAT(scripts.submit, HasSubstr("--array=1-4"));
  EXPECT_THAT(scripts.submit, HasSubstr("--array=1-8"));
  EXPECT_THAT(scripts.submit, HasSubstr("--dependency=\"afterok:$starts\""));
  EXPECT_THAT(scripts.submit, HasSubstr("--cpus-per-task=2"));
  // sbatch reads % in --output as a pattern: the directory's is doubled.
  EXPECT_THAT(scripts.submit,
              HasSubstr("--output=/runs/100%%/slurm/logs/start_%a.log"));

  job.replicas = 0;  // no bootstrap: the merge waits on the starts
  const std::string submit = FitSlurmScriptsOf(job).submit;
  EXPECT_THAT(submit, ::testing::Not(HasSubstr("fit_task.sbatch\" replica")));
  EXPECT_THAT(submit, HasSubstr("--dependency=\"afterok:$last\""));
}

}  // namespace
}  // namespace hbird
