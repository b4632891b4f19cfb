// A sweep over an identified controller model predicts each case with the
// identified G: a file holding the linearised model's own Markov blocks
// gives the same prediction as source linearised (a dense G from the file
// against the state-space one), case by case.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hbird/ilc/linear_model.h"
#include "hbird/scenario/identified_model_file.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/sweep/sweep_runner.h"
#include "hbird/sweep/sweep_spec.h"
#include "hbird/trial/campaign_setup.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

std::string IdentifiedSweepYaml(const std::string& controller_model) {
  std::string yaml = testing::TinyCampaignYaml("tiny", 3);
  const std::string analytic = "controller_model: {source: analytic}\n";
  yaml.replace(yaml.find(analytic), analytic.size(),
               "controller_model: " + controller_model + "\n");
  return yaml + R"(law: {name: norm-optimal}
sweep:
  grid:
    perturbation.inertia_scale: {linspace: [1, 2, 2], format: "[{}, {}, 1]"}
)";
}

TEST(SweepIdentifiedTest, ALinearisedModelsBlocksPredictAsTheLinearisedModel) {
  testing::TemporaryDirectory dir;
  const std::string linearised = (dir.path() / "linearised.yaml").string();
  std::ofstream(linearised) << IdentifiedSweepYaml("{source: linearised}");
  const CampaignSetup setup =
      PrepareCampaign(LoadScenarioFile(linearised, testing::BuiltinLaws()));
  IdentifiedModel model;
  model.sample_period_s = 0.02;
  model.num_samples = setup.num_samples;
  model.relative_degrees = setup.relative_degrees;
  for (int i = 0; i < setup.num_samples; ++i) {
    Eigen::MatrixXd block(3, 3);
    for (int j = 0; j < 3; ++j) {
      block.row(j) =
          MarkovParameter(setup.model, i + setup.relative_degrees[j] - 1)
              .row(j);
    }
    model.blocks.push_back(block);
  }
  std::ofstream(dir.path() / "model.json") << FormatIdentifiedModel(model, "");
  const std::string identified = (dir.path() / "identified.yaml").string();
  std::ofstream(identified)
      << IdentifiedSweepYaml("{source: identified, file: model.json}");
  LawRegistry& laws = testing::BuiltinLaws();
  const SweepSpec a = LoadSweepSpec(linearised, {}, laws);
  const SweepSpec b = LoadSweepSpec(identified, {}, laws);
  ASSERT_EQ(a.cases.size(), 2u);
  ASSERT_EQ(b.cases.size(), 2u);
  for (std::size_t c = 0; c < a.cases.size(); ++c) {
    const nlohmann::json pa =
        RunSweepCase(a, a.cases[c], CaseScenario(a, a.cases[c], {}, laws),
                     laws)["predicted"];
    const nlohmann::json pb =
        RunSweepCase(b, b.cases[c], CaseScenario(b, b.cases[c], {}, laws),
                     laws)["predicted"];
    ASSERT_TRUE(pb.contains("final_ratio")) << pb.dump();
    EXPECT_NEAR(pb["final_ratio"].get<double>(),
                pa["final_ratio"].get<double>(),
                1e-6 * pa["final_ratio"].get<double>())
        << c;
    EXPECT_NEAR(pb["norm_2"].get<double>(), pa["norm_2"].get<double>(), 1e-6)
        << c;
  }
}

}  // namespace
}  // namespace hbird
