// Every file in scenarios/ (found at run time, so a new file is covered
// without listing it): it parses, its resolved YAML is a fixed point, and a
// short one-trial campaign of it (of its first case, for a sweep file) runs
// finite and undiverged. With no disturbance, no CoM offset and no
// initial-state scatter the plant
// stays at rest under the first input (zero), so trial 1's error is the
// reference itself: its 2-norm must match the reference's, computed here in
// closed form.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "hbird/base/channels.h"
#include "hbird/output/paper_tables.h"
#include "hbird/reference/reference.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/sweep/sweep_spec.h"
#include "hbird/trial/campaign.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;

// One trial of 3 s: the shipped sines start at 1 s, so r is not zero.
const std::vector<std::string> kShort = {"trials=1", "timing.trial_length_s=3"};

std::vector<std::string> ShippedFiles() {
  std::vector<std::string> files;
  for (const auto& entry :
       fs::directory_iterator(std::string(HBIRD_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() == ".yaml") {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool IsSweepFile(const std::string& path) {
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("sweep:", 0) == 0) return true;
  }
  return false;
}

// ||r||_2 over the ILC grid t_n = n Ts, n = 0..N-1. Sine terms (the
// paper's reference) from their closed form, not from the reference part;
// other shapes through it (their own tests are in tests/reference/).
double ReferenceNorm(const ChannelReference& r, double sample_period_s,
                     int samples, int relative_degree) {
  double sum = 0.0;
  // Lifted sample n of a channel is time (n + its relative degree) Ts.
  for (int n = relative_degree; n < samples + relative_degree; ++n) {
    const double t = n * sample_period_s;
    double v = 0.0;
    for (const ReferenceTerm& term : r.terms) {
      if (term.type != ReferenceType::kSine) {
        v += TermValue(term, t);
        continue;
      }
      const double end = term.start_s + term.periods * term.period_s;
      if (t < term.start_s || t >= std::min(end, term.end_s)) continue;
      v += term.amplitude_rad *
           std::sin(2.0 * M_PI * (t - term.start_s) / term.period_s);
    }
    sum += v * v;
  }
  return std::sqrt(sum);
}

bool StartsAtRest(const Scenario& s) {
  const Vec3 zero = {0.0, 0.0, 0.0};
  // With tracking the reported norm is the weighted one, not r's.
  return !s.tracking.Active() && s.disturbances.empty() && s.plant.com_offset_m == zero &&
         s.perturbation.com_offset_m == zero &&
         s.stand.initial_angle_std_rad == zero &&
         s.stand.initial_rate_std_radps == zero;
}

void CheckSmokeCampaign(const std::string& file, const Scenario& scenario) {
  SCOPED_TRACE(file);
  // The resolved YAML reads back to the same scenario, and again to the
  // same text.
  const std::string text = EmitResolved(scenario);
  const Scenario again =
      ParseScenario(text, scenario.source_file, testing::BuiltinLaws());
  EXPECT_EQ(again, scenario);
  EXPECT_EQ(EmitResolved(again), text);

  const CampaignResult result = RunCampaign(scenario, testing::BuiltinLaws());
  ASSERT_FALSE(result.diverged) << result.divergence_message;
  ASSERT_EQ(result.trials.size(), static_cast<std::size_t>(scenario.trials));
  const TrialMetrics& trial = result.trials.front();
  EXPECT_FALSE(trial.diverged);
  const int samples = static_cast<int>(std::lround(
      scenario.timing.trial_length_s / scenario.timing.sample_period_s));
  for (std::size_t c = 0; c < kChannelNames.size(); ++c) {
    EXPECT_TRUE(std::isfinite(trial.error_2norm[c])) << kChannelNames[c];
    if (!StartsAtRest(scenario)) continue;
    const double expected = ReferenceNorm(scenario.reference.channels[c],
                                          scenario.timing.sample_period_s,
                                          samples, result.relative_degrees[c]);
    EXPECT_NEAR(trial.error_2norm[c], expected, 0.03 * expected + 1e-6)
        << kChannelNames[c];
  }
}

TEST(ShippedScenariosTest, EveryFileParsesRoundTripsAndRunsOneTrial) {
  const std::vector<std::string> files = ShippedFiles();
  ASSERT_GE(files.size(), 10u);
  int at_rest = 0;
  for (const std::string& file : files) {
    if (IsSweepFile(file)) {
      const SweepSpec spec =
          LoadSweepSpec(file, kShort, testing::BuiltinLaws());
      ASSERT_FALSE(spec.cases.empty()) << file;
      const Scenario first = CaseScenario(spec, spec.cases.front(), kShort,
                                          testing::BuiltinLaws());
      at_rest += StartsAtRest(first);
      CheckSmokeCampaign(file, first);
    } else {
      // A file with events runs up to the trial the last one starts at.
      std::vector<std::string> overrides = kShort;
      const Scenario full =
          LoadScenarioFile(file, testing::BuiltinLaws(), {});
      // Tracking instants are times of the trial: keep its length.
      if (full.tracking.Active()) overrides.pop_back();
      for (const EventSettings& event : full.events) {
        overrides[0] = fmt::format(
            "trials={}",
            std::max(std::stoi(overrides[0].substr(7)), event.from_trial));
      }
      const Scenario scenario =
          LoadScenarioFile(file, testing::BuiltinLaws(), overrides);
      at_rest += StartsAtRest(scenario);
      CheckSmokeCampaign(file, scenario);
    }
  }
  EXPECT_GE(at_rest, 3);  // the reference-norm check ran on some files
}

// The paper markers follow paper_table and the law, not the file name:
// each scenario `hbird paper` runs declares the table it stands in, and
// that table's row for its law is the one `hbird paper` prints it beside.
TEST(ShippedScenariosTest, PaperScenariosDeclareTheirTable) {
  int declared = 0;
  for (const PaperTable& table : PaperTables()) {
    for (const PaperTableEntry& entry : table.entries) {
      const Scenario scenario =
          LoadScenarioFile(std::string(HBIRD_SOURCE_DIR) + "/scenarios/" +
                               entry.scenario + ".yaml",
                           testing::BuiltinLaws());
      EXPECT_EQ(scenario.paper_table, table.number) << entry.scenario;
      EXPECT_EQ(FindPaperEntry(scenario.paper_table, scenario.law.name), &entry)
          << entry.scenario;
      ++declared;
    }
  }
  EXPECT_EQ(declared, 4);
  // A scenario that reproduces no table declares none.
  EXPECT_EQ(LoadScenarioFile(std::string(HBIRD_SOURCE_DIR) +
                                 "/scenarios/mismatch_inertia.yaml",
                             testing::BuiltinLaws())
                .paper_table,
            0);
}

}  // namespace
}  // namespace hbird
