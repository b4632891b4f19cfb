// Speed of the testbench, measured in one run so ratios are meaningful on a
// shared machine:
//  - raw mj_step of the stand model (the floor);
//  - a full 16-trial campaign of each paper scenario, in physics steps/s;
//  - the ILC update of every law at N = 1000 samples x 3 channels;
//  - the norm-optimal factorisation (done once per campaign);
//  - a trial's physics step with the stand's joint friction modelled
//    smoothly or by MuJoCo's constraints, against frictionless stepping.
// At the end it prints campaign-vs-raw stepping ratios.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <map>
#include <random>

#include "hbird/ilc/lifted_model.h"
#include "hbird/laws/constrained_norm_optimal_law.h"
#include "hbird/laws/law_registry.h"
#include "hbird/laws/plugin_loader.h"
#include "hbird/plant/controller_model.h"
#include "hbird/plant/plant.h"
#include "hbird/rig/law_replay.h"
#include "hbird/rig/learning_state.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/trial/campaign.h"
#include "hbird/trial/trial_runner.h"

namespace hbird {
namespace {

// The benchmarks' registry: the built-in laws and the gradient-optimal law
// compiled into a plugin (bench/gradient_optimal_plugin.cc).
LawRegistry& Laws() {
  static LawRegistry registry = [] {
    LawRegistry laws = LawRegistry::Builtin();
    LoadLawPlugin(HBIRD_BENCH_PLUGIN, laws);
    return laws;
  }();
  return registry;
}

std::string ScenarioPath(const std::string& name) {
  return std::string(HBIRD_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

// Raw mj_step of the stand model, reset every 10 s of simulated time like a
// trial, at rest and "turning" (each 10 s starts at 0.05 rad/s per axis; the
// reference peaks at 0.075 rad/s). With MuJoCo's friction constraints on the
// joint (plant.friction_model: constraint) only the turning case keeps them
// active; the shipped model has none. Ratios are quoted against both.
void BM_RawMjStep(benchmark::State& state, double initial_rate_rad_s) {
  const Scenario scenario =
      LoadScenarioFile(ScenarioPath("paper_noilc"), Laws());
  const Plant plant = Plant::Load(scenario.plant);
  UniqueMjData data = MakeData(plant.model());
  const int steps_per_trial = static_cast<int>(scenario.timing.trial_length_s /
                                               scenario.plant.timestep_s);
  int step = 0;
  for (auto _ : state) {
    if (step++ % steps_per_trial == 0) {
      plant.ResetToInitialState(data.get());
      for (int i = 0; i < 3; ++i) {
        data->qvel[plant.dof_address() + i] = initial_rate_rad_s;
      }
    }
    mj_step(plant.model(), data.get());
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_RawMjStep, at_rest, 0.0)->MinTime(1.0);
BENCHMARK_CAPTURE(BM_RawMjStep, turning, 0.05)->MinTime(1.0);

// One 10 s trial per iteration through TrialRunner (the PD stabiliser of
// paper_noilc, a 0.01 N m sine torque on roll and pitch with a 2 s period,
// so the joint keeps reversing), with the stand's joint friction (2e-4 N m,
// the realistic preset) modelled as `model`: none, the plant's smooth tanh
// torque, or MuJoCo's frictionloss constraints. Counts physics steps.
void BM_FrictionTrial(benchmark::State& state, const std::string& model) {
  Scenario scenario = LoadScenarioFile(ScenarioPath("paper_noilc"), Laws());
  scenario.plant.joint_frictionloss_nm = model == "none" ? 0.0 : 2e-4;
  scenario.plant.friction_model = model == "constraint"
                                      ? FrictionModel::kConstraint
                                      : FrictionModel::kSmooth;
  const Plant plant = Plant::Load(scenario.plant);
  const int rows = 1001;
  TrialRunner runner(plant, TrialSettingsOf(scenario, rows));
  Eigen::MatrixXd torque = Eigen::MatrixXd::Zero(rows, 3);
  for (int n = 0; n < rows; ++n) {
    const double t = n * scenario.timing.sample_period_s;
    torque(n, 0) = torque(n, 1) = 0.01 * std::sin(M_PI * t);
  }
  const Eigen::MatrixXd reference = Eigen::MatrixXd::Zero(rows, 3);
  std::int64_t steps = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(runner.Run(1, torque, reference));
    steps += static_cast<std::int64_t>(rows - 1) * runner.steps_per_sample();
  }
  state.counters["steps_per_s"] = benchmark::Counter(
      static_cast<double>(steps), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_FrictionTrial, none, "none")->MinTime(2.0);
BENCHMARK_CAPTURE(BM_FrictionTrial, smooth, "smooth")->MinTime(2.0);
BENCHMARK_CAPTURE(BM_FrictionTrial, constraint, "constraint")->MinTime(2.0);

// One full campaign per iteration; counts physics steps.
void BM_Campaign(benchmark::State& state, const std::string& scenario_name,
                 const std::vector<std::string>& overrides) {
  const Scenario scenario =
      LoadScenarioFile(ScenarioPath(scenario_name), Laws(), overrides);
  const double steps_per_trial =
      scenario.timing.trial_length_s / scenario.plant.timestep_s;
  for (auto _ : state) {
    CampaignResult result = RunCampaign(scenario, Laws());
    benchmark::DoNotOptimize(result);
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(state.iterations() * scenario.trials * steps_per_trial,
                         benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_Campaign, gradient_optimal, "paper_gilc",
                  std::vector<std::string>{})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
// The same law behind the plugin boundary (target: <= 1.05x the above).
BENCHMARK_CAPTURE(BM_Campaign, plugin_gradient_optimal, "paper_gilc",
                  std::vector<std::string>{"law.name=plugin-gradient-optimal"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
BENCHMARK_CAPTURE(BM_Campaign, gradient_fixed, "paper_gilc",
                  std::vector<std::string>{"law.name=gradient",
                                           "law.settings={}"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
BENCHMARK_CAPTURE(BM_Campaign, norm_optimal_dense, "paper_noilc",
                  std::vector<std::string>{"law.settings.solver=dense"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
BENCHMARK_CAPTURE(BM_Campaign, norm_optimal_riccati, "paper_noilc",
                  std::vector<std::string>{})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
// The same campaigns with disturbances evaluated every physics step. The
// "_no_effect" variants evaluate everything but apply a zero wrench, so the
// motion is the undisturbed one and only the evaluation cost differs.
BENCHMARK_CAPTURE(BM_Campaign, gradient_optimal_paper_gust_no_effect,
                  "paper_gilc_gust",
                  std::vector<std::string>{
                      "trials=16",
                      "disturbances=[{type: paper_gust, scale_nm: 0}]"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
BENCHMARK_CAPTURE(BM_Campaign, gradient_optimal_dryden_no_effect, "paper_gilc",
                  std::vector<std::string>{
                      "disturbances=[{type: dryden, severity: light}]",
                      "aerodynamics.drag_area_m2=0",
                      "aerodynamics.rotor_drag_coefficient=0"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
BENCHMARK_CAPTURE(BM_Campaign, gradient_optimal_paper_gust, "paper_gilc_gust",
                  std::vector<std::string>{"trials=16"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
BENCHMARK_CAPTURE(BM_Campaign, gradient_optimal_dryden, "paper_gilc",
                  std::vector<std::string>{
                      "disturbances=[{type: dryden, severity: light}]"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

// The controller's lifted model of the paper scenario (N = 1000, 3 x 3).
const StateSpaceLiftedModel& PaperLiftedModel() {
  static const StateSpaceLiftedModel* model = [] {
    const Scenario scenario =
        LoadScenarioFile(ScenarioPath("paper_noilc"), Laws());
    const Plant plant = Plant::Load(scenario.plant);
    const DiscreteLinearModel sampled = BuildControllerModel(scenario, plant);
    const int n = static_cast<int>(
        scenario.timing.trial_length_s / scenario.timing.sample_period_s + 0.5);
    return new StateSpaceLiftedModel(sampled, n, RelativeDegrees(sampled));
  }();
  return *model;
}

void BM_LawUpdate(benchmark::State& state, const std::string& law_name,
                  const std::map<std::string, std::vector<double>>& settings) {
  const LiftedModel& g = PaperLiftedModel();
  std::unique_ptr<LearningLaw> law = Laws().Create(law_name, settings, 3);
  law->Reset(g);
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 1e-2);
  Eigen::VectorXd error(g.output_size()),
      input = Eigen::VectorXd::Zero(g.input_size());
  for (int i = 0; i < error.size(); ++i) error[i] = noise(rng);
  for (auto _ : state) {
    benchmark::DoNotOptimize(input = law->Update(input, error));
  }
}
BENCHMARK_CAPTURE(BM_LawUpdate, p_type, "p-type", {})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LawUpdate, d_type, "d-type", {})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LawUpdate, pd_type, "pd-type", {})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LawUpdate, gradient, "gradient", {})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LawUpdate, gradient_optimal, "gradient-optimal", {})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LawUpdate, plugin_gradient_optimal,
                  "plugin-gradient-optimal", {})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LawUpdate, norm_optimal_dense, "norm-optimal", {})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LawUpdate, norm_optimal_riccati, "norm-optimal",
                  {{"solver", {1.0}}})
    ->Unit(benchmark::kMicrosecond);

// The constrained norm-optimal update with its limits active (issue 19's
// target: at most 5x the unconstrained Riccati update above). The limit is
// half the largest input the unconstrained step asks for, so about half the
// samples' step is cut; each iteration solves the same problem from u = 0,
// the active set of the previous call kept (what a campaign whose saturated
// stretch does not move sees). BM_ConstrainedUpdateCold drops it each time.
void ConstrainedUpdate(benchmark::State& state, bool cold) {
  const LiftedModel& g = PaperLiftedModel();
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 1e-2);
  Eigen::VectorXd error(g.output_size());
  for (int i = 0; i < error.size(); ++i) error[i] = noise(rng);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(g.input_size());
  std::unique_ptr<LearningLaw> plain =
      Laws().Create("norm-optimal", {{"solver", {1.0}}}, 3);
  plain->Reset(g);
  const double limit = 0.5 * plain->Update(zero, error).cwiseAbs().maxCoeff();
  std::unique_ptr<LearningLaw> law =
      Laws().Create("constrained-norm-optimal", {{"limit_nm", {limit}}}, 3);
  law->Reset(g);
  for (auto _ : state) {
    if (cold) {
      state.PauseTiming();
      law->Reset(g);  // forgets the factorisation of the last active set
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(law->Update(zero, error));
  }
  const auto& constrained =
      dynamic_cast<const ConstrainedNormOptimalLaw&>(*law);
  state.counters["newton_iterations"] = constrained.last_iterations();
  state.counters["active_samples"] = constrained.last_active_samples();
}
void BM_ConstrainedUpdate(benchmark::State& state) {
  ConstrainedUpdate(state, false);
}
void BM_ConstrainedUpdateCold(benchmark::State& state) {
  ConstrainedUpdate(state, true);
}
BENCHMARK(BM_ConstrainedUpdate)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ConstrainedUpdateCold)->Unit(benchmark::kMicrosecond);

void BM_NormOptimalReset(benchmark::State& state, double solver) {
  const LiftedModel& g = PaperLiftedModel();
  for (auto _ : state) {
    std::unique_ptr<LearningLaw> law =
        Laws().Create("norm-optimal", {{"solver", {solver}}}, 3);
    law->Reset(g);
    benchmark::DoNotOptimize(law);
  }
}
BENCHMARK_CAPTURE(BM_NormOptimalReset, dense_factorisation, 0.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_NormOptimalReset, riccati, 1.0)
    ->Unit(benchmark::kMillisecond);

// What `hbird learn` adds per call (rig/law_replay.h): replaying a law over
// 50 recorded trials at N = 1000 x 3 (the Reset, which every call did
// before, is not timed), and the size of that state file.
void BM_LearnReplay(benchmark::State& state, const std::string& law_name,
                    const std::map<std::string, std::vector<double>>& settings,
                    bool applied_inputs) {
  constexpr int kRecordedTrials = 50;
  const LiftedModel& g = PaperLiftedModel();
  LearningState recorded;
  recorded.law = law_name;
  recorded.law_settings = settings;
  recorded.input_from =
      applied_inputs ? InputSource::kLog : InputSource::kCommanded;
  recorded.scenario_sha256 = std::string(64, '0');
  recorded.num_samples = g.num_samples();
  recorded.relative_degrees = {1, 1, 1};
  recorded.next_trial = kRecordedTrials + 1;
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 1e-2);
  std::unique_ptr<LearningLaw> law = Laws().Create(law_name, settings, 3);
  law->Reset(g);
  Eigen::VectorXd input = Eigen::VectorXd::Zero(g.input_size());
  for (int k = 0; k < kRecordedTrials; ++k) {
    LearntTrial trial;
    trial.error_rad.resize(g.output_size());
    for (Eigen::Index i = 0; i < trial.error_rad.size(); ++i) {
      trial.error_rad[i] = noise(rng);
    }
    trial.error_2norm_rad = ErrorTwoNorms(trial.error_rad);
    if (applied_inputs) trial.applied_input_nm = 0.9 * input;
    input = law->Update(UpdateInputOf(recorded, trial, input), trial.error_rad);
    recorded.trials.push_back(std::move(trial));
  }
  recorded.input_nm = input;
  for (auto _ : state) {
    state.PauseTiming();
    std::unique_ptr<LearningLaw> fresh = Laws().Create(law_name, settings, 3);
    fresh->Reset(g);
    state.ResumeTiming();
    ReplayLaw(*fresh, recorded, "bench");
  }
  state.counters["state_MB"] =
      static_cast<double>(FormatLearningState(recorded).size()) / 1e6;
}
BENCHMARK_CAPTURE(BM_LearnReplay, norm_optimal_riccati_q_growth, "norm-optimal",
                  {{"solver", {1.0}}, {"q_growth", {1.2}}}, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LearnReplay, norm_optimal_dense, "norm-optimal", {}, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LearnReplay, gradient_optimal_input_from_log,
                  "gradient-optimal", {}, true)
    ->Unit(benchmark::kMillisecond);

// Console output plus the ratios, from the same run.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      // With --benchmark_repetitions, ratios use the medians.
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median") {
        continue;
      }
      const auto it = run.counters.find("steps_per_s");
      if (it != run.counters.end()) rates_[run.benchmark_name()] = it->second;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::map<std::string, double> raw;
    for (const auto& [name, rate] : rates_) {
      if (name.rfind("BM_RawMjStep/", 0) == 0) {
        raw[name.substr(13, name.find('/', 13) - 13)] = rate;
      }
    }
    std::map<std::string, double> friction;
    for (const auto& [name, rate] : rates_) {
      if (name.rfind("BM_FrictionTrial/", 0) == 0) {
        friction[name.substr(17, name.find('/', 17) - 17)] = rate;
      }
    }
    if (friction.count("none") != 0) {
      fmt::print("\n");
      for (const auto& [kind, rate] : friction) {
        fmt::print(
            "trial step, friction {}: {:.0f} steps/s, {:.2f}x the "
            "frictionless step's time\n",
            kind, rate, friction["none"] / rate);
      }
    }
    if (raw.empty()) return;
    fmt::print("\n");
    for (const auto& [kind, rate] : raw) {
      fmt::print("raw mj_step ({}): {:.0f} steps/s\n", kind, rate);
    }
    for (const auto& [name, rate] : rates_) {
      if (name.rfind("BM_Campaign", 0) != 0) continue;
      fmt::print("{}: {:.0f} steps/s", name.substr(0, name.find("/min_time")),
                 rate);
      for (const auto& [kind, raw_rate] : raw) {
        fmt::print(", {:.2f}x raw ({})", raw_rate / rate, kind);
      }
      fmt::print("\n");
    }
  }

 private:
  std::map<std::string, double> rates_;
};

}  // namespace
}  // namespace hbird

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  hbird::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
