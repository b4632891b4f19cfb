#include "hbird/cli/rig_commands.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <memory>
#include <ostream>
#include <stdexcept>

#include "hbird/base/atomic_file.h"
#include "hbird/base/error_kinds.h"
#include "hbird/base/exit_code.h"
#include "hbird/base/sha256.h"
#include "hbird/base/text_file.h"
#include "hbird/cli/command_errors.h"
#include "hbird/cli/command_set.h"
#include "hbird/cli/commands.h"
#include "hbird/disturbances/disturbance_set.h"
#include "hbird/laws/law_registry.h"
#include "hbird/plots/comparison_plot.h"
#include "hbird/rig/law_replay.h"
#include "hbird/rig/learning_state.h"
#include "hbird/rig/rig_files.h"
#include "hbird/rig/state_lock.h"
#include "hbird/scenario/scenario_emitter.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/trial/campaign_setup.h"
#include "hbird/trial/tracking_task.h"
#include "hbird/trial/trial_runner.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;

// A mistake in what the user handed us (exit 1, like a bad scenario).
class RigInputError : public ScenarioError {
 public:
  using ScenarioError::ScenarioError;
};

void RefuseExisting(const std::string& path, const char* flag) {
  std::error_code error;
  if (fs::exists(fs::symlink_status(path, error))) {
    throw RigInputError(fmt::format(
        "{} {}: the file exists; hbird never overwrites a result (choose "
        "another name)",
        flag, path));
  }
}

std::string NormsText(const std::array<double, 3>& norms) {
  return fmt::format("roll {:.6e} pitch {:.6e} yaw {:.6e} rad", norms[0],
                     norms[1], norms[2]);
}

// The input file for the lifted input: torque rows and the rotor commands
// the mixer gives for them at the collective thrust.
std::string InputFileText(const Scenario& scenario, const CampaignSetup& setup,
                          const Eigen::VectorXd& input) {
  const Eigen::MatrixXd torque =
      TorqueRows(input, setup.num_samples, setup.rows, 0);
  Eigen::MatrixXd controls(setup.rows, 4);
  const Plant& plant = setup.nominal;
  for (int n = 0; n < setup.rows; ++n) {
    controls.row(n) =
        plant.rotors()
            .Mix(plant.collective_thrust_n(), torque.row(n).transpose())
            .transpose();
  }
  return FormatRigInput(scenario.timing.sample_period_s, torque, controls);
}

// Refused rather than silently flown as the base scenario: events change
// the law, the model or the plant between trials, and the rig bridge does
// not follow them (yet).
void RefuseEvents(const Scenario& scenario, const std::string& file,
                  const char* command) {
  if (!scenario.events.empty()) {
    throw RigInputError(fmt::format(
        "{}: events: hbird {} does not follow events across trials; remove "
        "`events:` (or fly each phase as its own scenario)",
        file, command));
  }
}

InputSource InputSourceOf(const std::string& word) {
  if (word == "commanded" || word.empty()) return InputSource::kCommanded;
  if (word == "log") return InputSource::kLog;
  throw RigInputError(fmt::format("--input-from {}: expected commanded or log",
                                  word.substr(0, 40)));
}

// The state belongs to this scenario: each field named, so a user sees
// which one differs (the SHA-256 catches everything else).
void CheckStateAgainstScenario(const LearningState& state,
                               const LearnOptions& options,
                               const Scenario& scenario,
                               const CampaignSetup& setup,
                               const std::string& sha, InputSource source) {
  const std::string& path = options.state_file;
  const auto fail = [&](const std::string& key, const std::string& there,
                        const std::string& here) {
    throw RigInputError(fmt::format(
        "--state {}: {}: {} there, {} in {} (the state of another campaign)",
        path, key, there, here, options.scenario_file));
  };
  if (state.law != scenario.law.name) fail("law", state.law, scenario.law.name);
  for (const auto& [name, values] : scenario.law.settings) {
    const auto it = state.law_settings.find(name);
    if (it == state.law_settings.end() || it->second != values) {
      fail("law_settings." + name,
           it == state.law_settings.end()
               ? std::string("missing")
               : fmt::format("{}", fmt::join(it->second, ", ")),
           fmt::format("{}", fmt::join(values, ", ")));
    }
  }
  for (const auto& [name, values] : state.law_settings) {
    if (!scenario.law.settings.count(name)) {
      fail("law_settings." + name, "set", "not a setting");
    }
  }
  if (state.num_samples != setup.num_samples) {
    fail("num_samples", std::to_string(state.num_samples),
         std::to_string(setup.num_samples));
  }
  if (state.relative_degrees != setup.relative_degrees) {
    fail("relative_degrees",
         fmt::format("{}", fmt::join(state.relative_degrees, ", ")),
         fmt::format("{}", fmt::join(setup.relative_degrees, ", ")));
  }
  if (state.input_from != source) {
    fail("input_from", InputSourceName(state.input_from),
         fmt::format("--input-from {}", InputSourceName(source)));
  }
  if (state.scenario_sha256 != sha) {
    fail("scenario_sha256", state.scenario_sha256.substr(0, 12),
         sha.substr(0, 12));
  }
}

// The rig log's torque rows 0 .. N-1, lifted like an input.
Eigen::VectorXd LiftedTorque(const Eigen::MatrixXd& torque, int num_samples) {
  Eigen::VectorXd lifted(3 * num_samples);
  for (int n = 0; n < num_samples; ++n) {
    lifted.segment<3>(3 * n) = torque.row(n).transpose();
  }
  return lifted;
}

// Learns from one log: the trial is appended and the next input set.
void LearnFromLog(const LearnOptions& options, const Scenario& scenario,
                  const CampaignSetup& setup, const TaskLiftedModel* task,
                  LearningLaw& law, LearningState& state, std::ostream& out,
                  std::ostream& err) {
  RigLog log;
  try {
    log = ReadRigLog(options.log_file, scenario.timing.sample_period_s,
                     setup.rows);
  } catch (const std::runtime_error& error) {
    throw RigInputError(error.what());
  }
  for (std::size_t k = 0; k < state.trials.size(); ++k) {
    if (state.trials[k].log_sha256 == log.sha256) {
      throw RigInputError(fmt::format(
          "--log {}: already learnt from as trial {} (the same bytes); give "
          "the log of trial {}",
          options.log_file, k + 1, state.next_trial));
    }
  }
  // The rig must have played the input it was given for this trial; a log
  // of another trial would teach the law the wrong error. With
  // --input-from log the torque may differ (saturated, delayed): the law is
  // given what was applied, and the difference is reported.
  const Eigen::MatrixXd given =
      TorqueRows(state.input_nm, setup.num_samples, setup.rows, 0);
  const double mismatch = (log.torque_nm - given).cwiseAbs().maxCoeff();
  LearntTrial trial;
  if (state.input_from == InputSource::kCommanded) {
    if (!(mismatch <= 1e-6)) {
      throw RigInputError(fmt::format(
          "--log {}: its torque differs from the input hbird gave for trial "
          "{} by up to {:.3g} N m (the log of another trial? a rig that "
          "saturates or delays: --input-from log)",
          options.log_file, state.next_trial, mismatch));
    }
  } else {
    trial.applied_input_nm = LiftedTorque(log.torque_nm, setup.num_samples);
    if (mismatch > 0.0) {
      err << fmt::format(
          "hbird: note: --log {}: the applied torque differs from the input "
          "given for trial {} by up to {:.3g} N m; learning from the applied "
          "one\n",
          options.log_file, state.next_trial, mismatch);
    }
  }
  trial.log_sha256 = log.sha256;
  trial.error_rad = setup.lifted_reference - setup.Lift(log.angles_rad);
  trial.error_2norm_rad = ErrorTwoNorms(trial.error_rad);
  const Eigen::VectorXd next =
      law.Update(UpdateInputOf(state, trial, state.input_nm),
                 LawError(task, trial.error_rad));
  if (next.size() != state.input_nm.size() || !next.allFinite()) {
    throw RunError(
        fmt::format("the {} update after trial {} produced a non-finite input",
                    scenario.law.name, state.next_trial));
  }
  if (scenario.tracking.Active()) {
    out << fmt::format(
        "trial {}: error 2-norm {} (weighted by tracking; whole trial {})\n",
        state.next_trial,
        NormsText(WeightedErrorNorms(*task, trial.error_rad).two_norm),
        NormsText(trial.error_2norm_rad));
  } else {
    out << fmt::format("trial {}: error 2-norm {}\n", state.next_trial,
                       NormsText(trial.error_2norm_rad));
  }
  state.trials.push_back(std::move(trial));
  state.input_nm = next;
  ++state.next_trial;
}

// The input file goes first, then the state, each atomically: a learn
// interrupted between the two leaves the new input beside the old state.
// Running the same command again computes the same input (everything is
// deterministic), finds it already in --out and completes the pair; any
// other existing --out is refused.
void WriteInputThenState(const LearnOptions& options,
                         const std::string& input_text,
                         const LearningState& state, std::ostream& err) {
  std::error_code error;
  const fs::file_status status = fs::symlink_status(options.input_file, error);
  if (fs::exists(status)) {
    std::string existing;
    if (fs::is_regular_file(status)) {
      try {
        existing =
            ReadTextFile(options.input_file, input_text.size() + 1, "input");
      } catch (const TextFileError&) {
      }
    }
    if (existing != input_text) {
      throw RigInputError(fmt::format(
          "--out {}: the file exists; hbird never overwrites a result "
          "(choose another name)",
          options.input_file));
    }
    err << fmt::format(
        "hbird: note: --out {} already holds this input (a learn "
        "interrupted before it wrote the state): completing it\n",
        options.input_file);
  } else {
    WriteFileAtomically(options.input_file, input_text);
  }
  std::string state_text;
  try {
    state_text = FormatLearningState(state);
  } catch (const LearningStateError& e) {
    throw RigInputError(
        fmt::format("--state {}: {}", options.state_file, e.what()));
  }
  WriteFileAtomically(options.state_file, state_text);
}

int Learn(const LearnOptions& options, LawRegistry& registry, std::ostream& out,
          std::ostream& err) {
  if (options.state_file.empty() || options.input_file.empty()) {
    throw RigInputError("learn needs --state and --out");
  }
  const InputSource source = InputSourceOf(options.input_from);
  const Scenario scenario =
      LoadScenarioFile(options.scenario_file, registry, options.overrides);
  RefuseEvents(scenario, options.scenario_file, "learn");
  PrintNotes(scenario, err);
  const std::string sha = Sha256Hex(EmitResolved(scenario, false));
  const CampaignSetup setup = PrepareCampaign(scenario);
  const std::unique_ptr<TaskLiftedModel> task = MakeTrackingTask(
      scenario, setup, LawUsesInputLimits(registry, scenario.law.name));
  const std::unique_ptr<LearningLaw> law =
      registry.Create(scenario.law.name, scenario.law.settings, 3);
  for (const std::string& warning : law->Reset(
           task ? *task : static_cast<const LiftedModel&>(*setup.lifted))) {
    err << "hbird: warning: " << warning << "\n";
  }

  // From here to the state's rename: one transaction on the state file.
  const StateLock lock(options.state_file);
  LearningState state;
  std::error_code error;
  const bool started =
      fs::exists(fs::symlink_status(options.state_file, error));
  if (options.log_file.empty()) {
    if (started) {
      throw RigInputError(fmt::format(
          "--state {}: a campaign has started already; give --log with the "
          "trial the rig flew (or a new state file)",
          options.state_file));
    }
    state.scenario_sha256 = sha;
    state.law = scenario.law.name;
    state.law_settings = scenario.law.settings;
    state.input_from = source;
    state.num_samples = setup.num_samples;
    state.relative_degrees = setup.relative_degrees;
    state.input_nm = Eigen::VectorXd::Zero(3 * setup.num_samples);
  } else {
    if (!started) {
      throw RigInputError(fmt::format(
          "--state {}: no such state; start the campaign without --log",
          options.state_file));
    }
    try {
      state = ReadLearningState(options.state_file);
    } catch (const LearningStateError& e) {
      throw RigInputError(e.what());
    }
    CheckStateAgainstScenario(state, options, scenario, setup, sha, source);
    try {
      ReplayLaw(*law, state, options.state_file, task.get());
    } catch (const LearningStateError& e) {
      throw RigInputError(e.what());
    }
    LearnFromLog(options, scenario, setup, task.get(), *law, state, out, err);
  }
  WriteInputThenState(options, InputFileText(scenario, setup, state.input_nm),
                      state, err);
  out << fmt::format("trial {}: input written to {}\n", state.next_trial,
                     options.input_file);
  return kExitOk;
}

// Where `replay --compare` draws its plot: beside --out, FILE_compare.png.
std::string ComparisonPlotPath(const std::string& log_file) {
  return fs::path(log_file).replace_extension("").string() + "_compare.png";
}

int Replay(const ReplayOptions& options, LawRegistry& registry,
           std::ostream& out, std::ostream& err) {
  if (options.input_file.empty() || options.log_file.empty()) {
    throw RigInputError("replay needs --input and --out");
  }
  const Scenario scenario =
      LoadScenarioFile(options.scenario_file, registry, options.overrides);
  RefuseEvents(scenario, options.scenario_file, "replay");
  RefuseExisting(options.log_file, "--out");
  if (!options.compare_file.empty()) {
    RefuseExisting(ComparisonPlotPath(options.log_file), "the comparison plot");
  }
  const CampaignSetup setup = PrepareCampaign(scenario);
  const double ts = scenario.timing.sample_period_s;
  Eigen::MatrixXd torque;
  std::optional<RigLog> measured;
  try {
    torque = ReadRigInput(options.input_file, ts, setup.rows);
    if (!options.compare_file.empty()) {
      measured = ReadRigLog(options.compare_file, ts, setup.rows);
    }
  } catch (const std::runtime_error& error) {
    throw RigInputError(error.what());
  }
  // The plant receives the input delayed like a campaign's would be.
  const int delay = scenario.perturbation.input_delay_samples;
  Eigen::MatrixXd applied = Eigen::MatrixXd::Zero(setup.rows, 3);
  for (int n = delay; n < setup.rows; ++n)
    applied.row(n) = torque.row(n - delay);

  const Plant& plant = setup.plant();
  TrialRunner runner(plant, TrialSettingsOf(scenario, setup.rows));
  DisturbanceSet disturbances(scenario, plant.rotor_positions_m(),
                              plant.model()->opt.timestep);
  runner.set_disturbances(&disturbances);
  disturbances.BeginTrial(options.trial);
  const TrialRecord record =
      runner.Run(options.trial, applied, setup.reference);
  if (record.diverged) {
    throw RunError(fmt::format("the simulated trial diverged: {}",
                               record.divergence_reason));
  }
  WriteFileAtomically(options.log_file,
                      FormatRigLog(ts, record.output_rad, torque));
  const std::array<double, 3> simulated =
      ErrorTwoNorms(setup.lifted_reference - setup.Lift(record.output_rad));
  out << "simulated: error 2-norm " << NormsText(simulated) << "\n";
  if (measured) {
    const std::array<double, 3> real = ErrorTwoNorms(
        setup.lifted_reference - setup.Lift(measured->angles_rad));
    const std::array<double, 3> gap = ErrorTwoNorms(
        setup.Lift(measured->angles_rad) - setup.Lift(record.output_rad));
    out << "measured:  error 2-norm " << NormsText(real) << "\n";
    out << "measured - simulated: 2-norm " << NormsText(gap) << "\n";
    TrialComparison comparison;
    comparison.title =
        fmt::format("{}, trial {}", scenario.name, options.trial);
    comparison.time_s =
        Eigen::VectorXd::LinSpaced(setup.rows, 0.0, ts * (setup.rows - 1));
    comparison.reference_rad = setup.reference;
    comparison.measured_rad = measured->angles_rad;
    comparison.simulated_rad = record.output_rad;
    const std::string plot = ComparisonPlotPath(options.log_file);
    try {
      WriteComparisonPlot(comparison, plot);
      out << "plot written to " << plot << "\n";
    } catch (const std::exception& error) {
      // The numbers are the result; a missing picture is only a warning.
      err << "hbird: warning: no comparison plot: " << error.what() << "\n";
    }
  }
  out << "log written to " << options.log_file << "\n";
  return kExitOk;
}

}  // namespace

int LearnCommand(const LearnOptions& options, LawRegistry& registry,
                 std::ostream& out, std::ostream& err) {
  return RunReportingErrors(err, kExitRuntimeFailure,
                            [&] { return Learn(options, registry, out, err); });
}

int ReplayCommand(const ReplayOptions& options, LawRegistry& registry,
                  std::ostream& out, std::ostream& err) {
  return RunReportingErrors(err, kExitRuntimeFailure, [&] {
    return Replay(options, registry, out, err);
  });
}

void AddLearnCommand(CommandSet& commands) {
  auto options = std::make_shared<LearnOptions>();
  CLI::App* command = commands.Add(
      "learn", "The rig's learning step: the next trial's input from a log",
      [options](CommandContext& context) {
        return LearnCommand(*options, context.laws, context.out, context.err);
      });
  command->add_option("FILE", options->scenario_file, "Scenario YAML file")
      ->required();
  command
      ->add_option("--state", options->state_file,
                   "Learning state (JSON), created by the first call")
      ->required();
  command->add_option("--log", options->log_file,
                      "The trial the rig flew (rig log CSV); omit to start");
  command
      ->add_option("-o,--out", options->input_file,
                   "The next trial's input (CSV), must not exist")
      ->required();
  command
      ->add_option("--input-from", options->input_from,
                   "The input the law learns with: commanded (the one hbird "
                   "gave) or log (the torque the rig logged it applied); "
                   "fixed by the first call")
      ->check(CLI::IsMember({"commanded", "log"}));
  CommandSet::AddSetOption(command, &options->overrides);
  commands.AddLawOptions(command);
}

void AddReplayCommand(CommandSet& commands) {
  auto options = std::make_shared<ReplayOptions>();
  CLI::App* command = commands.Add(
      "replay", "Fly an input file on the simulated stand",
      [options](CommandContext& context) {
        return ReplayCommand(*options, context.laws, context.out, context.err);
      });
  command->add_option("FILE", options->scenario_file, "Scenario YAML file")
      ->required();
  command
      ->add_option("--input", options->input_file,
                   "Input file (CSV, as hbird learn writes it)")
      ->required();
  command
      ->add_option("-o,--out", options->log_file,
                   "Simulated log (rig log CSV), must not exist")
      ->required();
  command->add_option("--compare", options->compare_file,
                      "A measured rig log to compare with");
  command
      ->add_option("--trial", options->trial,
                   "Trial number whose disturbance realisation to use")
      ->check(CLI::Range(1, 1000000));
  CommandSet::AddSetOption(command, &options->overrides);
  commands.AddLawOptions(command);
}

}  // namespace hbird
