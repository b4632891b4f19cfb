// A run directory of synthetic trials (render_test_support.h) written by
// RunWriter as `hbird run` leaves one, for the tests of the commands that
// read a finished run (render): no campaign needed.
#ifndef HBIRD_TESTS_SYNTHETIC_RUN_H_
#define HBIRD_TESTS_SYNTHETIC_RUN_H_

#include <fmt/format.h>
#include <stdlib.h>

#include <filesystem>
#include <functional>
#include <string>

#include "hbird/output/run_writer.h"
#include "hbird/scenario/scenario_file.h"
#include "tests/support/render_test_support.h"
#include "tests/support/test_support.h"

namespace hbird::testing {

struct SyntheticRun {
  std::string name;
  int trials = 2;
  double trial_length_s = 0.2;
  std::string render;  // the render: section's flow map, e.g. "{fps: 30}"
  // Trial k's attitude offset from the reference (rad; 0: perfect tracking).
  std::function<double(int)> offset_rad = [](int) { return 0.05; };
};

// Writes `run` (scenario from `root`/s.yaml on the shipped model) with
// trial k's error 2-norms {1/k, 0.5/k, 0} and input 2-norm 0.01 k; returns
// the scenario. DISPLAY is unset: rendering is off-screen.
inline Scenario WriteSyntheticRun(const std::filesystem::path& root,
                                  const std::string& run,
                                  const SyntheticRun& spec) {
  unsetenv("DISPLAY");
  const std::string yaml = fmt::format(
      "name: {}\ntrials: {}\n"
      "plant: {{model_file: {}}}\n"
      "timing: {{trial_length_s: {}}}\n"
      "render: {}\n",
      spec.name, spec.trials, ShippedModelPath(), spec.trial_length_s,
      spec.render);
  const Scenario scenario =
      ParseScenario(yaml, (root / "s.yaml").string(), BuiltinLaws());
  RunWriter writer(scenario, run);
  for (int k = 1; k <= spec.trials; ++k) {
    TrialMetrics metrics;
    metrics.trial = k;
    metrics.error_2norm = {1.0 / k, 0.5 / k, 0.0};
    metrics.input_2norm = 0.01 * k;
    writer.AddTrial(
        SyntheticTrial(spec.trial_length_s, 0.01, spec.offset_rad(k), 0.2, k),
        metrics);
  }
  writer.Finish(CampaignResult{}, 1.0);
  return scenario;
}

}  // namespace hbird::testing

#endif  // HBIRD_TESTS_SYNTHETIC_RUN_H_
