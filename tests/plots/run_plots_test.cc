// What convergence.png draws: the paper's markers only where the scenario
// declares its table, a diverged trial marked, coinciding channels each
// visible; and the script gnuplot actually accepts.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "hbird/plots/plots.h"
#include "hbird/plots/png_check.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;

// Three trials whose roll and pitch norms coincide (the paper's reference
// is the same sine on both), yaw zero.
RunDirectory ThreeTrials(const std::string& name, const std::string& law,
                         int paper_table) {
  RunDirectory run;
  run.scenario.name = name;
  run.scenario.law.name = law;
  run.scenario.paper_table = paper_table;
  for (int k = 1; k <= 3; ++k) {
    TrialMetrics m;
    m.trial = k;
    m.error_2norm = {1.92 / k, 1.92 / k, 0.0};
    run.trials.push_back(m);
  }
  return run;
}

TEST(RunPlotsTest, PaperMarkersFollowTheDeclaredTableNotTheName) {
  // Named like a paper scenario, but declaring no table: no markers.
  EXPECT_THAT(
      RunPlotScript(ThreeTrials("paper_gilc", "gradient-optimal", 0), false),
      Not(HasSubstr("paper,")));
  // Any name, declaring Table 3 with the G-ILC law: Table 3's G-ILC values
  // (1.92, 1.38, 0.532, 0.309 at trials 1, 3, 6, 16 for pitch).
  const std::string script =
      RunPlotScript(ThreeTrials("my_study", "gradient-optimal", 3), false);
  EXPECT_THAT(script, HasSubstr("paper, G-ILC (without disturbance): pitch"));
  EXPECT_THAT(script, HasSubstr("paper, G-ILC (without disturbance): roll"));
  // The paper's headings say theta/phi for pitch/roll: one name per curve.
  EXPECT_THAT(script, Not(HasSubstr("theta")));
  EXPECT_THAT(script, Not(HasSubstr("phi")));
  EXPECT_THAT(script, HasSubstr("16 0.309\n"));
  EXPECT_THAT(script, HasSubstr("6 0.532\n"));
  // Table 4 for NO-ILC: its yaw column (e_psi) ends at 0.446 at trial 10.
  EXPECT_THAT(RunPlotScript(ThreeTrials("x", "norm-optimal", 4), false),
              HasSubstr("10 0.446\n"));
  // A law the paper does not report: no markers.
  EXPECT_THAT(RunPlotScript(ThreeTrials("x", "p-type", 3), false),
              Not(HasSubstr("paper,")));
}

TEST(RunPlotsTest, ADivergedTrialIsMarked) {
  RunDirectory run = ThreeTrials("x", "p-type", 0);
  run.trials[2].diverged = true;
  run.trials[2].error_2norm = {std::nan(""), std::nan(""), std::nan("")};
  const std::string script = RunPlotScript(run, false);
  EXPECT_THAT(script, HasSubstr("set arrow from 3, graph 0 to 3, graph 1"));
  EXPECT_THAT(script, HasSubstr("title 'trial 3 diverged'"));
  EXPECT_THAT(RunPlotScript(ThreeTrials("x", "p-type", 0), false),
              Not(HasSubstr("diverged")));
}

TEST(RunPlotsTest, CoincidingChannelsDifferInPointDashAndSize) {
  std::set<int> points, dashes;
  for (std::size_t c = 0; c < kChannelStyles.size(); ++c) {
    points.insert(kChannelStyles[c].point_type);
    dashes.insert(kChannelStyles[c].dash_type);
    // Drawn in channel order: each later point is larger, so it rings the
    // earlier one at the same place instead of covering it.
    if (c > 0) {
      EXPECT_GT(kChannelStyles[c].point_size, kChannelStyles[c - 1].point_size);
    }
  }
  EXPECT_EQ(points.size(), 3u);
  EXPECT_EQ(dashes.size(), 3u);
  const std::string script =
      RunPlotScript(ThreeTrials("x", "gradient-optimal", 3), false);
  // roll and pitch (yaw is all zero: not on a log axis) with their styles.
  for (std::size_t c = 0; c < 2; ++c) {
    EXPECT_THAT(script, HasSubstr(fmt::format("dt {} pt {} ps {}",
                                              kChannelStyles[c].dash_type,
                                              kChannelStyles[c].point_type,
                                              kChannelStyles[c].point_size)))
        << c;
  }
}

// The text between "set output 'NAME'" and the next "set output".
std::string FigureCommands(const std::string& script, const std::string& name) {
  const std::string start = "set output '" + name + "'\n";
  const std::size_t from = script.find(start);
  if (from == std::string::npos) return "";
  const std::size_t to = script.find("set output\n", from + start.size());
  return script.substr(from, to - from);
}

// Yaw under a roll/pitch reference: 1e-15 rad at trial 1 (round-off),
// real errors after it (the other channels' motion couples in).
TEST(RunPlotsTest, PointsAtRoundOffAreLeftOutWithANote) {
  RunDirectory run = ThreeTrials("x", "p-type", 0);
  run.trials[0].error_2norm[2] = 1.2e-15;
  run.trials[1].error_2norm[2] = 3e-3;
  run.trials[2].error_2norm[2] = 2e-3;
  const std::string script = RunPlotScript(run, false);
  // No data point at round-off: the log axis keeps the real decades.
  EXPECT_THAT(script, Not(HasSubstr("e-15")));
  EXPECT_THAT(script, HasSubstr("2 0.003\n3 0.002\n"));
  for (const char* file : {"convergence.png", "convergence_relative.png"}) {
    const std::string figure = FigureCommands(script, file);
    ASSERT_FALSE(figure.empty()) << file;
    EXPECT_THAT(figure, HasSubstr("yaw not drawn at trial 1: error 2-norm "
                                  "below 1e-09 rad, round-off"))
        << file;
  }
  // No e_k / e_1 over a round-off first trial: yaw has no relative curve.
  EXPECT_THAT(FigureCommands(script, "convergence.png"),
              HasSubstr("title 'yaw'"));
  EXPECT_THAT(FigureCommands(script, "convergence_relative.png"),
              Not(HasSubstr("title 'yaw'")));

  // Every trial at round-off: the note says so.
  for (TrialMetrics& m : run.trials) m.error_2norm[2] = 1e-16;
  EXPECT_THAT(RunPlotScript(run, false),
              HasSubstr("yaw not drawn in every trial"));

  // A tiny error on a channel whose recorded reference is not zero is
  // tracking, not round-off.
  TrialRecord record;
  record.reference_rad = Eigen::MatrixXd::Zero(4, 3);
  EXPECT_EQ(TrialsAtRoundOff(run, &record)[2], (std::vector<int>{1, 2, 3}));
  EXPECT_TRUE(TrialsAtRoundOff(run, &record)[0].empty());
  record.reference_rad(2, 2) = 0.1;
  EXPECT_TRUE(TrialsAtRoundOff(run, &record)[2].empty());
}

// Outside the axes, below them: the curves keep the plot's whole width.
TEST(RunPlotsTest, TheLegendIsOutsideTheAxes) {
  const std::string script =
      RunPlotScript(ThreeTrials("x", "gradient-optimal", 3), false);
  for (const char* file :
       {"convergence.png", "convergence.svg", "convergence_relative.png"}) {
    const std::string figure = FigureCommands(script, file);
    EXPECT_THAT(figure, HasSubstr("set key outside below")) << file;
    EXPECT_THAT(figure, Not(HasSubstr("set key top right"))) << file;
    EXPECT_THAT(figure, Not(HasSubstr("set key inside"))) << file;
  }
}

TEST(RunPlotsTest, EveryPngHasAnSvgTwinDrawnTheSame) {
  const std::string script =
      RunPlotScript(ThreeTrials("x", "gradient-optimal", 3), false);
  const std::vector<std::string> files = RunPlotFiles(false);
  ASSERT_EQ(files.size(), 4u);
  for (const std::string& stem : {"convergence", "convergence_relative"}) {
    const std::string png = FigureCommands(script, stem + ".png");
    const std::string svg = FigureCommands(script, stem + ".svg");
    ASSERT_FALSE(png.empty());
    // The same commands after the output line.
    EXPECT_EQ(png.substr(png.find('\n')), svg.substr(svg.find('\n'))) << stem;
  }
  EXPECT_EQ(RunPlotFiles(true).size(), 10u);
}

TEST(RunPlotsTest, RelativeConvergenceDividesByTrialOne) {
  const std::string figure =
      FigureCommands(RunPlotScript(ThreeTrials("x", "p-type", 0), false),
                     "convergence_relative.png");
  ASSERT_FALSE(figure.empty());
  EXPECT_THAT(figure, HasSubstr("e\\_k / e\\_1"));
  // Norms 1.92 / k: the ratios are 1, 1/2, 1/3 (data blocks precede the
  // figures, so look for them in the whole script).
  const std::string script =
      RunPlotScript(ThreeTrials("x", "p-type", 0), false);
  EXPECT_THAT(script, HasSubstr("1 1\n2 0.5\n3 0.333"));
}

TEST(RunPlotsTest, TrackingTrialsFollowTheKeyAndEvents) {
  RunDirectory run = ThreeTrials("x", "p-type", 0);
  for (int k = 1; k <= 9; ++k) run.trial_files[k] = "unused";
  EventSettings gust;
  gust.name = "gust";
  gust.from_trial = 4;
  run.scenario.events = {gust};
  // Default: first, every event's first trial, last.
  EXPECT_EQ(TrackingTrials(run), (std::vector<int>{1, 4, 9}));
  run.scenario.output.tracking_trials = {kLastTrial, 2};
  EXPECT_EQ(TrackingTrials(run), (std::vector<int>{2, 9}));
  // A trial without time series is not drawn.
  run.trial_files.erase(2);
  EXPECT_EQ(TrackingTrials(run), (std::vector<int>{9}));
  run.trial_files.clear();
  EXPECT_TRUE(TrackingTrials(run).empty());
}

TEST(RunPlotsTest, GnuplotDrawsTheScriptWithMarkersAndDivergence) {
  const ::hbird::testing::TemporaryDirectory temp("hbird_run_plots_");
  const std::string pattern = temp.path().string();
  RunDirectory run = ThreeTrials("x", "gradient-optimal", 3);
  run.trials[2].diverged = true;
  run.trials[2].error_2norm = {std::nan(""), std::nan(""), std::nan("")};
  {
    const PlotWorkspace workspace(pattern);
    workspace.Write("plots.gp", RunPlotScript(run, false));
    try {
      workspace.RunGnuplot("plots.gp");
    } catch (const PlotToolMissing&) {
      GTEST_SKIP() << "no gnuplot";
    }
    for (const std::string& file : RunPlotFiles(false)) {
      const std::string to = (fs::path(pattern) / file).string();
      if (fs::path(file).extension() == ".svg") {
        workspace.InstallSvg(file, to);
      } else {
        workspace.InstallPng(file, to);
      }
    }
  }
  EXPECT_TRUE(fs::file_size(fs::path(pattern) / "convergence.png") > 1000);
  EXPECT_TRUE(fs::file_size(fs::path(pattern) / "convergence.svg") > 1000);
}

}  // namespace
}  // namespace hbird
