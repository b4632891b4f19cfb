// The command boundary: one error line, and the exit code the README
// documents for the kind of error.
#include "hbird/cli/command_errors.h"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "hbird/base/atomic_file.h"
#include "hbird/base/error_kinds.h"
#include "hbird/base/exit_code.h"
#include "hbird/base/numeric_csv.h"
#include "hbird/base/text_file.h"
#include "hbird/fit/fit_tasks.h"
#include "hbird/laws/law_config.h"
#include "hbird/laws/plugin_law.h"
#include "hbird/output/run_directory.h"
#include "hbird/plant/mujoco_messages.h"
#include "hbird/plant/plant.h"
#include "hbird/plots/gnuplot.h"
#include "hbird/render/offscreen_context.h"
#include "hbird/report/report_directory.h"
#include "hbird/rig/learning_state.h"
#include "hbird/scenario/scenario_file.h"

namespace hbird {
namespace {

template <typename Error>
int ExitCodeOfThrowing(std::ostringstream& err, int otherwise) {
  return RunReportingErrors(err, otherwise,
                            []() -> int { throw Error("x.yaml: bad key"); });
}

TEST(CommandErrorsTest, InputErrorsExitOneWhateverTheBlockDoes) {
  for (int otherwise : {kExitBadInput, kExitRuntimeFailure}) {
    std::ostringstream err;
    EXPECT_EQ(ExitCodeOfThrowing<ScenarioError>(err, otherwise), kExitBadInput);
    EXPECT_EQ(ExitCodeOfThrowing<ConfigError>(err, otherwise), kExitBadInput);
    EXPECT_EQ(ExitCodeOfThrowing<RunDirectoryError>(err, otherwise),
              kExitBadInput);
  }
}

TEST(CommandErrorsTest, RunErrorsExitTwoWhateverTheBlockDoes) {
  for (int otherwise : {kExitBadInput, kExitRuntimeFailure}) {
    std::ostringstream err;
    EXPECT_EQ(ExitCodeOfThrowing<OutputError>(err, otherwise),
              kExitRuntimeFailure);
    EXPECT_EQ(ExitCodeOfThrowing<MujocoError>(err, otherwise),
              kExitRuntimeFailure);
    EXPECT_EQ(ExitCodeOfThrowing<PluginError>(err, otherwise),
              kExitRuntimeFailure);
  }
}

TEST(CommandErrorsTest, UnclassifiedErrorsExitWithTheBlocksCode) {
  std::ostringstream err;
  EXPECT_EQ(ExitCodeOfThrowing<std::runtime_error>(err, kExitRuntimeFailure),
            kExitRuntimeFailure);
  EXPECT_EQ(ExitCodeOfThrowing<std::invalid_argument>(err, kExitBadInput),
            kExitBadInput);
}

// Every hbird exception is one of the two kinds, the one its documentation
// says (the exit code follows from it).
template <typename Error>
constexpr bool kIsInput =
    std::is_base_of_v<InputError, Error> && !std::is_base_of_v<RunError, Error>;
template <typename Error>
constexpr bool kIsRun =
    std::is_base_of_v<RunError, Error> && !std::is_base_of_v<InputError, Error>;
static_assert(kIsInput<ScenarioError> && kIsInput<ConfigError> &&
              kIsInput<ModelError> && kIsInput<RunDirectoryError> &&
              kIsInput<ReportInputError> && kIsInput<TextFileError> &&
              kIsInput<CsvError> && kIsInput<LearningStateError> &&
              kIsInput<FitTaskError>);
static_assert(kIsRun<OutputError> && kIsRun<PluginError> && kIsRun<PlotError> &&
              kIsRun<PlotToolMissing> && kIsRun<RenderError> &&
              kIsRun<MujocoError>);

TEST(CommandErrorsTest, PrintsTheErrorOnceOnOneLine) {
  std::ostringstream err;
  ExitCodeOfThrowing<std::runtime_error>(err, kExitRuntimeFailure);
  EXPECT_EQ(err.str(), "hbird: error: x.yaml: bad key\n");
}

TEST(CommandErrorsTest, ABodyThatReturnsKeepsItsCodeAndPrintsNothing) {
  std::ostringstream err;
  EXPECT_EQ(RunReportingErrors(err, kExitRuntimeFailure,
                               [] { return kExitDiverged; }),
            kExitDiverged);
  EXPECT_EQ(err.str(), "");
}

}  // namespace
}  // namespace hbird
