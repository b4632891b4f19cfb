// hbird render on a run directory written by RunWriter (synthetic trials, no
// campaign): videos and stills land where documented, bad options are one
// line with exit code 1. Also the render: scenario section and the plots.
#include "hbird/cli/render_command.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hbird/cli/command_errors.h"
#include "hbird/cli/commands.h"
#include "hbird/output/run_directory.h"
#include "hbird/output/run_writer.h"
#include "hbird/plots/plots.h"
#include "hbird/plots/png_check.h"
#include "hbird/scenario/scenario_file.h"
#include "tests/support/render_test_support.h"
#include "tests/support/synthetic_run.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

namespace fs = std::filesystem;

class RenderCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    run_ = (root_ / "run").string();
    scenario_ = testing::WriteSyntheticRun(
        root_, run_,
        {.name = "paper_gilc_test",
         .trials = 3,
         .trial_length_s = 0.5,
         .render = "{width_px: 96, height_px: 64}",
         .offset_rad = [](int k) { return 0.1 / k; }});
  }

  int Render(RenderOptions options) {
    options.run_directory = run_;
    return RenderCommand(options, out_, err_);
  }

  testing::TemporaryDirectory temp_dir_{"hbird_render_cmd_"};
  const fs::path root_ = temp_dir_.path();
  Scenario scenario_;
  std::string run_;
  std::ostringstream out_;
  std::ostringstream err_;
};

TEST_F(RenderCommandTest, TrialCsvReadsBackAsWritten) {
  const RunDirectory run = ReadRunDirectory(run_);
  ASSERT_EQ(run.trial_files.size(), 3u);
  EXPECT_EQ(run.trials.size(), 3u);
  EXPECT_DOUBLE_EQ(run.trials[1].error_2norm[0], 0.5);
  const TrialRecord expected = testing::SyntheticTrial(0.5, 0.01, 0.05, 0.2, 2);
  const TrialRecord read = ReadTrial(run, 2);
  EXPECT_EQ(read.qpos, expected.qpos);  // round-trip precision
  EXPECT_EQ(read.disturbance_wrench, expected.disturbance_wrench);
  EXPECT_EQ(read.reference_rad, expected.reference_rad);
}

TEST_F(RenderCommandTest, DefaultIsFirstAndLastTrialSideBySide) {
  ASSERT_EQ(Render({}), kExitOk) << err_.str();
  EXPECT_TRUE(fs::is_regular_file(run_ + "/trials_001_vs_003.mp4"));
  EXPECT_THAT(out_.str(),
              HasSubstr("trials_001_vs_003.mp4 (15 frames, 96x64, 30 fps"))
      << out_.str();
  EXPECT_EQ(err_.str(), "");
}

TEST_F(RenderCommandTest, SingleLayoutWritesOneVideoPerTrial) {
  RenderOptions options;
  options.trials = "1,last";
  options.layout = RenderLayout::kSingle;
  options.jobs = 2;
  ASSERT_EQ(Render(options), kExitOk) << err_.str();
  EXPECT_TRUE(fs::is_regular_file(run_ + "/trial_001.mp4"));
  EXPECT_TRUE(fs::is_regular_file(run_ + "/trial_003.mp4"));
  EXPECT_FALSE(fs::exists(run_ + "/trial_002.mp4"));
}

TEST_F(RenderCommandTest, StillIsAPng) {
  RenderOptions options;
  options.still_time_s = 0.2;
  options.output_file = (root_ / "still.png").string();
  options.overrides = {"render.width_px=128"};
  ASSERT_EQ(Render(options), kExitOk) << err_.str();
  std::ifstream in(options.output_file, std::ios::binary);
  char signature[8] = {};
  in.read(signature, 8);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG");
}

TEST_F(RenderCommandTest, BadOptionsAreOneLineAndExitCodeOne) {
  RenderOptions options;
  options.trials = "1,7";
  EXPECT_EQ(Render(options), kExitBadInput);
  EXPECT_EQ(err_.str(),
            "hbird: error: --trials 1,7: expected trial numbers in [1, 3] or "
            "last, separated by commas, got '7'\n");
  err_.str("");
  options.trials = "1,2,3";
  EXPECT_EQ(Render(options), kExitBadInput);
  EXPECT_THAT(err_.str(),
              HasSubstr("layout side-by-side shows 2 trials, got 3"));
  err_.str("");
  options = {};
  options.run_directory = (root_ / "nowhere").string();
  EXPECT_EQ(RenderCommand(options, out_, err_), kExitBadInput);
  EXPECT_THAT(err_.str(), HasSubstr("not a directory"));
  const std::string message = err_.str();
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1);
}

TEST_F(RenderCommandTest, OutWithTwoVideosIsRefused) {
  RenderOptions options;
  options.layout = RenderLayout::kSingle;
  options.output_file = (root_ / "x.mp4").string();
  EXPECT_EQ(Render(options), kExitBadInput);
  EXPECT_FALSE(fs::exists(options.output_file));
}

TEST_F(RenderCommandTest, BadTrialFilesModelsAndCamerasAreRefusedAsBadInput) {
  const auto refused = [&](const std::string& expected,
                           RenderOptions options = {}) {
    err_.str("");
    EXPECT_EQ(Render(options), kExitBadInput) << expected;
    const std::string message = err_.str();
    EXPECT_THAT(message, HasSubstr(expected)) << message;
    EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
    EXPECT_FALSE(fs::exists(run_ + "/trials_001_vs_003.mp4"));
  };
  const std::string last = run_ + "/trial_003.csv";
  const std::string csv = [&] {
    std::ifstream in(last);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  }();
  // Cut at a line boundary: every line parses, half the trial is missing.
  std::ofstream(last, std::ios::trunc)
      << csv.substr(0, csv.size() / 2)
             .substr(0, csv.substr(0, csv.size() / 2).rfind('\n') + 1);
  refused("the file is cut off");
  // NaN in qpos: nothing to draw.
  std::string nan_pose = csv;
  const std::size_t row = nan_pose.find('\n', nan_pose.find('\n') + 1) + 1;
  const std::size_t last_field = nan_pose.rfind(',', nan_pose.find('\n', row));
  nan_pose.replace(last_field + 1, nan_pose.find('\n', row) - last_field - 1,
                   "nan");
  std::ofstream(last, std::ios::trunc) << nan_pose;
  refused("qpos_3 = nan is not finite");
  // The last trial of summary.json has no file: "last" does not quietly
  // become trial 2.
  fs::remove(last);
  refused("no time series of trial 3");
  std::ofstream(last) << csv;
  RenderOptions camera;
  camera.overrides = {"render.camera=nosuch"};
  refused("render.camera: no camera 'nosuch' in the model", camera);
}

TEST_F(RenderCommandTest, StillOutsideTheTrialIsOneLineAndExitCodeOne) {
  // The synthetic trials span [0, 0.5] s.
  for (const double time_s : {0.51, -0.1, 7.0}) {
    err_.str("");
    RenderOptions options;
    options.still_time_s = time_s;
    options.output_file = (root_ / "late.png").string();
    EXPECT_EQ(Render(options), kExitBadInput) << time_s;
    const std::string message = err_.str();
    EXPECT_EQ(message.rfind("hbird: error: --still ", 0), 0u) << message;
    EXPECT_THAT(message, HasSubstr("outside trial 1, which spans [0, 0.5] s"))
        << message;
    EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1);
    EXPECT_FALSE(fs::exists(options.output_file));
  }
  // Both ends are in the span.
  RenderOptions options;
  options.still_time_s = 0.5;
  options.output_file = (root_ / "end.png").string();
  EXPECT_EQ(Render(options), kExitOk) << err_.str();
  EXPECT_TRUE(fs::is_regular_file(options.output_file));
}

TEST_F(RenderCommandTest, IgnoredOptionsWithStillAreRefused) {
  struct Case {
    RenderOptions options;
    std::string expected;
  };
  RenderOptions with_jobs;
  with_jobs.still_time_s = 0.2;
  with_jobs.jobs = 2;
  RenderOptions single_two_trials;
  single_two_trials.still_time_s = 0.2;
  single_two_trials.layout = RenderLayout::kSingle;
  single_two_trials.trials = "1,3";
  RenderOptions single_default_trials = single_two_trials;  // render.trials
  single_default_trials.trials.clear();
  const Case cases[] = {
      {with_jobs,
       "hbird: error: --jobs applies to videos; --still renders "
       "one frame\n"},
      {single_two_trials,
       "hbird: error: --still with layout single shows one trial, got 2 (use "
       "--trials N or --layout side-by-side)\n"},
      {single_default_trials,
       "hbird: error: --still with layout single shows one trial, got 2 (use "
       "--trials N or --layout side-by-side)\n"},
  };
  for (const Case& c : cases) {
    err_.str("");
    out_.str("");
    EXPECT_EQ(Render(c.options), kExitBadInput);
    EXPECT_EQ(err_.str(), c.expected);
    EXPECT_EQ(out_.str(), "");
  }
  // What the refusals point to works.
  RenderOptions one_trial = single_two_trials;
  one_trial.trials = "3";
  err_.str("");
  EXPECT_EQ(Render(one_trial), kExitOk) << err_.str();
  EXPECT_TRUE(fs::is_regular_file(run_ + "/trial_003_t0.20s.png"));
}

TEST_F(RenderCommandTest, PlotsAreWrittenAsPngs) {
  const std::vector<std::string> plots = WriteRunPlots(run_);
  // Five plots, each a PNG and its SVG twin.
  ASSERT_EQ(plots.size(), 10u);
  for (const char* name : {"convergence.png", "convergence_relative.png",
                           "tracking.png", "error.png", "input.png"}) {
    const std::string path = run_ + "/" + name;
    std::ifstream in(path, std::ios::binary);
    char signature[8] = {};
    in.read(signature, 8);
    EXPECT_EQ(std::string(signature + 1, 3), "PNG") << path;
    EXPECT_GT(fs::file_size(path), 5000u) << path;  // something was drawn
    EXPECT_EQ(PngDefect(path), "") << path;
  }
}

TEST(ParseTrialListTest, AcceptsNumbersAndLast) {
  EXPECT_EQ(ParseTrialList("1,16", 16), (std::vector<int>{1, 16}));
  EXPECT_EQ(ParseTrialList("2, last", 9), (std::vector<int>{2, 9}));
  EXPECT_THROW(ParseTrialList("0", 9), UsageError);
  EXPECT_THROW(ParseTrialList("1,", 9), UsageError);
  EXPECT_THROW(ParseTrialList("a", 9), UsageError);
}

// --- render: in scenario files -------------------------------------------

Scenario Parse(const std::string& yaml) {
  return ParseScenario(
      "plant: {model_file: " + testing::ShippedModelPath() + "}\n" + yaml,
      "/tmp/r.yaml", testing::BuiltinLaws());
}

std::string ErrorOf(const std::string& yaml) {
  try {
    Parse(yaml);
  } catch (const ScenarioError& error) {
    return error.what();
  }
  return "no error";
}

TEST(RenderSettingsTest, DefaultsAndRoundTrip) {
  const Scenario defaults = Parse("");
  EXPECT_EQ(defaults.render.width_px, 640);
  EXPECT_EQ(defaults.render.height_px, 480);
  EXPECT_EQ(defaults.render.fps, 30);
  EXPECT_EQ(defaults.render.camera, "stand");
  EXPECT_TRUE(defaults.render.shadows);
  EXPECT_EQ(defaults.render.trials, (std::vector<int>{1, kLastTrial}));
  EXPECT_EQ(defaults.render.layout, RenderLayout::kSideBySide);

  const Scenario custom = Parse(
      "render: {width_px: 1280, height_px: 720, fps: 60, camera: top, "
      "shadows: false, reflections: false, trials: [2, 5, last], layout: "
      "single}\n");
  EXPECT_EQ(custom.render.trials, (std::vector<int>{2, 5, kLastTrial}));
  const std::string text = EmitResolved(custom);
  EXPECT_THAT(text, HasSubstr("  trials: [2, 5, last]\n"));
  const Scenario again =
      ParseScenario(text, "/tmp/r.yaml", testing::BuiltinLaws());
  EXPECT_EQ(EmitResolved(again), text);
  EXPECT_EQ(again.render.width_px, 1280);
  EXPECT_EQ(again.render.layout, RenderLayout::kSingle);
  EXPECT_FALSE(again.render.reflections);
}

TEST(RenderSettingsTest, RangeErrorsAreOneLine) {
  EXPECT_EQ(ErrorOf("render: {width_px: 641}\n"),
            "/tmp/r.yaml:2:20: render.width_px: expected an even integer in "
            "[16, 8192], got 641");
  EXPECT_EQ(ErrorOf("render: {fps: 0}\n"),
            "/tmp/r.yaml:2:15: render.fps: expected an integer in [1, 240], "
            "got 0");
  EXPECT_EQ(ErrorOf("render: {trials: [1, 17]}\n"),
            "/tmp/r.yaml:2:22: render.trials[1]: expected a trial number in "
            "[1, 16] or last, got 17");
  EXPECT_EQ(ErrorOf("render: {trials: [1, 2, 3]}\n"),
            "/tmp/r.yaml:2:18: render.trials: expected 2 trials for layout "
            "side-by-side, got 3");
  EXPECT_EQ(ErrorOf("render: {layout: tiled}\n"),
            "/tmp/r.yaml:2:18: render.layout: expected one of single, "
            "side-by-side, got tiled (did you mean 'single'?)");
}

}  // namespace
}  // namespace hbird
