#include "hbird/cli/identify_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>

#include "hbird/base/atomic_file.h"
#include "hbird/base/exit_code.h"
#include "hbird/base/json_number.h"
#include "hbird/base/sha256.h"
#include "hbird/base/text_file.h"
#include "hbird/base/version.h"
#include "hbird/cli/command_errors.h"
#include "hbird/cli/command_set.h"
#include "hbird/ilc/markov_identification.h"
#include "hbird/output/run_directory.h"
#include "hbird/plant/mujoco_messages.h"
#include "hbird/rig/rig_files.h"
#include "hbird/scenario/identified_model_file.h"
#include "hbird/trial/lift_rows.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;
using IdentifyJson = nlohmann::ordered_json;

constexpr int kIdentifyChannels = 3;

// Records that cannot be identified from (exit 1, like a bad scenario).
class IdentifyInputError : public InputError {
 public:
  using InputError::InputError;
};

struct IdentifyRecordFile {
  std::string path;
  std::string sha256;
  int trial = 0;
};

struct IdentifyRecords {
  std::string kind;  // "run directory" or "rig logs"
  std::string directory;
  std::string input_meaning;
  std::string output_meaning;
  double sample_period_s = 0.0;
  int num_samples = 0;
  std::vector<IdentifyRecordFile> files;
  std::vector<Eigen::VectorXd> inputs, outputs;  // lifted, one per trial
};

// Rows 0..N-1 of a rows x 3 torque, stacked sample by sample.
Eigen::VectorXd LiftIdentifyInput(const Eigen::MatrixXd& torque,
                                  int num_samples) {
  Eigen::VectorXd u(kIdentifyChannels * num_samples);
  for (int n = 0; n < num_samples; ++n) {
    u.segment<kIdentifyChannels>(kIdentifyChannels * n) =
        torque.row(n).transpose();
  }
  return u;
}

void RequireFiniteRecord(const Eigen::VectorXd& v, const std::string& path,
                         const char* what) {
  if (!v.allFinite()) {
    throw IdentifyInputError(fmt::format(
        "{}: expected finite {} in every sample used, got an empty or "
        "non-finite cell",
        path, what));
  }
}

int MaxIdentifyDegree(const std::vector<int>& degrees) {
  return *std::max_element(degrees.begin(), degrees.end());
}

IdentifyRecords ReadRunIdentifyRecords(const IdentifyOptions& options,
                                       const std::vector<int>& degrees,
                                       const LawRegistry& registry) {
  const std::string& dir = options.sources.front();
  const RunDirectory run = ReadRunDirectory(dir, {}, &registry);
  IdentifyRecords r;
  r.kind = "run directory";
  r.directory = dir;
  r.input_meaning = "u_req_<ch>_nm (the torque the law requested)";
  r.output_meaning = "ym_<ch>_rad (the measured angles the law learnt from)";
  r.sample_period_s = run.scenario.timing.sample_period_s;
  const int run_samples = static_cast<int>(
      std::lround(run.scenario.timing.trial_length_s / r.sample_period_s));
  if (options.sample_period_s > 0 &&
      std::abs(options.sample_period_s - r.sample_period_s) >
          1e-9 * r.sample_period_s) {
    throw UsageError(fmt::format(
        "--sample-period-s {}: expected the run's {} s ({}/scenario.yaml) or "
        "none",
        options.sample_period_s, r.sample_period_s, dir));
  }
  r.num_samples = options.samples > 0 ? options.samples : run_samples;
  if (r.num_samples > run_samples) {
    throw UsageError(
        fmt::format("--samples {}: expected at most the run's N = {} ({})",
                    options.samples, run_samples, dir));
  }
  for (const TrialMetrics& m : run.trials) {
    const auto file = run.trial_files.find(m.trial);
    if (m.diverged || file == run.trial_files.end()) continue;
    const std::string text =
        ReadTextFile(file->second, kMaxRunFileBytes, "trial file");
    const TrialRecord record = ReadTrialCsv(file->second, m.trial);
    const int rows = r.num_samples + std::max(0, MaxIdentifyDegree(degrees));
    if (record.measured_rad.rows() < rows) {
      throw IdentifyInputError(fmt::format(
          "{}: expected at least N + max relative degree = {} rows, got {}",
          file->second, rows, record.measured_rad.rows()));
    }
    r.inputs.push_back(
        LiftIdentifyInput(record.requested_torque_nm, r.num_samples));
    r.outputs.push_back(LiftRows(record.measured_rad, degrees, r.num_samples));
    RequireFiniteRecord(r.inputs.back(), file->second, "u_req_*_nm");
    RequireFiniteRecord(r.outputs.back(), file->second, "ym_*_rad");
    r.files.push_back({file->second, Sha256Hex(text), m.trial});
  }
  return r;
}

IdentifyRecords ReadRigIdentifyRecords(const IdentifyOptions& options,
                                       const std::vector<int>& degrees) {
  if (!(options.sample_period_s > 0) || options.samples < 1) {
    throw UsageError(
        "rig logs: expected --sample-period-s S and --samples N (the "
        "scenario's timing.sample_period_s and trial length / sample period; "
        "a run directory has its own)");
  }
  IdentifyRecords r;
  r.kind = "rig logs";
  r.input_meaning = "tau_<ch>_nm (the ILC torque the rig applied)";
  r.output_meaning = "<ch>_rad (the measured angles)";
  r.sample_period_s = options.sample_period_s;
  r.num_samples = options.samples;
  const int rows = r.num_samples + std::max(0, MaxIdentifyDegree(degrees));
  int trial = 0;
  for (const std::string& path : options.sources) {
    std::error_code error;
    if (fs::is_directory(path, error)) {
      throw UsageError(fmt::format(
          "{}: a directory among rig logs (give one run directory alone, or "
          "log files)",
          path));
    }
    const RigLog log = ReadRigLog(path, r.sample_period_s, rows);
    r.inputs.push_back(LiftIdentifyInput(log.torque_nm, r.num_samples));
    r.outputs.push_back(LiftRows(log.angles_rad, degrees, r.num_samples));
    r.files.push_back({path, log.sha256, ++trial});
  }
  return r;
}

std::vector<int> IdentifyDegreesOf(const IdentifyOptions& options) {
  if (options.relative_degrees.empty()) return {1, 1, 1};
  if (options.relative_degrees.size() != kIdentifyChannels) {
    throw UsageError(fmt::format(
        "--relative-degrees: expected 3 integers (roll, pitch, yaw), got {}",
        options.relative_degrees.size()));
  }
  for (int degree : options.relative_degrees) {
    if (degree < 0) {
      throw UsageError(fmt::format(
          "--relative-degrees: expected integers >= 0, got {}", degree));
    }
  }
  return options.relative_degrees;
}

void CheckRecordsExcited(const IdentifyRecords& r) {
  if (r.inputs.size() < 2) {
    throw IdentifyInputError(fmt::format(
        "{}: expected at least 2 trials (the model is identified from the "
        "differences to the first), got {}",
        r.directory.empty() ? r.kind : r.directory, r.inputs.size()));
  }
  for (std::size_t k = 1; k < r.inputs.size(); ++k) {
    if ((r.inputs[k] - r.inputs[0]).norm() > 0) return;
  }
  throw IdentifyInputError(fmt::format(
      "{}: every trial's input equals the first trial's: the records hold "
      "nothing to identify from (fly inputs that differ)",
      r.files.front().path));
}

IdentifyJson IdentifyDetailsJson(const IdentifyOptions& options,
                                 const IdentifyRecords& r,
                                 const MarkovEstimate& e) {
  IdentifyJson energy = IdentifyJson::array();
  for (int j = 0; j < kIdentifyChannels; ++j) {
    IdentifyJson row = IdentifyJson::array();
    for (int c = 0; c < kIdentifyChannels; ++c) {
      double sum = 0.0;
      for (const Eigen::MatrixXd& g : e.blocks) sum += g(j, c) * g(j, c);
      row.push_back(sum);
    }
    energy.push_back(row);
  }
  IdentifyJson files = IdentifyJson::array();
  std::vector<int> trials;
  for (const IdentifyRecordFile& f : r.files) {
    files.push_back(
        {{"path", f.path}, {"sha256", f.sha256}, {"trial", f.trial}});
    trials.push_back(f.trial);
  }
  const int blocks = static_cast<int>(e.blocks.size());
  return {
      {"regularisation",
       {{"kind", "ridge"},
        {"relative", options.ridge},
        {"absolute", e.ridge},
        {"meaning",
         "per output channel min ||Phi theta - dy||^2 + ridge ||theta||^2, "
         "dy the outputs' differences to trial 1, Phi their inputs' "
         "differences; ridge = relative * mean(diag(Phi^T Phi))"}}},
      {"truncation",
       {{"num_blocks", blocks},
        {"impulse_response_length_s", blocks * r.sample_period_s},
        {"record_samples_used", r.num_samples},
        {"record_rows_used",
         r.num_samples +
             std::max(0, MaxIdentifyDegree(IdentifyDegreesOf(options)))}}},
      {"fit",
       {{"relative_residual", JsonNumber<IdentifyJson>(e.relative_residual)},
        {"relative_residual_per_output", e.relative_residual_per_output},
        {"difference_trials", static_cast<int>(r.inputs.size()) - 1},
        {"equations_per_output", e.equations},
        {"unknowns_per_output", e.unknowns},
        {"condition_number", JsonNumber<IdentifyJson>(e.condition_number)},
        {"numerical_rank", e.numerical_rank},
        {"rank_tolerance", kRankTolerance},
        {"pair_energy_rad2_per_nm2", energy},
        {"pair_energy_meaning",
         "sum over blocks of g_i(output, input)^2; row: roll, pitch, yaw "
         "angle; column: roll, pitch, yaw torque"}}},
      {"data",
       {{"source", r.kind},
        {"directory", r.directory},
        {"input", r.input_meaning},
        {"output", r.output_meaning},
        {"trials_used", trials},
        {"files", files}}},
      {"provenance",
       {{"hbird_version", kVersion},
        {"mujoco_version", MujocoVersion()},
        {"command_line", options.command_line}}}};
}

}  // namespace

int IdentifyCommand(const IdentifyOptions& options, LawRegistry& registry,
                    std::ostream& out, std::ostream& err) {
  std::string text;
  std::string summary;
  const int read = RunReportingErrors(err, kExitBadInput, [&] {
    if (options.output_file.empty()) {
      throw UsageError("-o FILE: expected the file to write the model to");
    }
    if (!std::isfinite(options.ridge) || options.ridge < 0) {
      throw UsageError(fmt::format("--ridge {}: expected a finite number >= 0",
                                   options.ridge));
    }
    std::error_code error;
    if (!options.overwrite &&
        fs::exists(fs::symlink_status(options.output_file, error))) {
      throw UsageError(fmt::format(
          "-o {}: the file exists; hbird never overwrites a file without "
          "--overwrite (choose another name)",
          options.output_file));
    }
    RequirePlainFileOrAbsent(options.output_file);
    if (options.sources.empty()) {
      throw UsageError("SOURCE: expected a run directory or rig logs");
    }
    const std::vector<int> degrees = IdentifyDegreesOf(options);
    const bool run_directory =
        options.sources.size() == 1 && fs::is_directory(options.sources[0]);
    const IdentifyRecords records =
        run_directory ? ReadRunIdentifyRecords(options, degrees, registry)
                      : ReadRigIdentifyRecords(options, degrees);
    CheckRecordsExcited(records);
    const int blocks =
        options.blocks > 0 ? options.blocks : records.num_samples;
    if (blocks > records.num_samples) {
      throw UsageError(fmt::format("--blocks {}: expected at most N = {}",
                                   options.blocks, records.num_samples));
    }
    const MarkovEstimate estimate = EstimateMarkovBlocksRelativeRidge(
        records.inputs, records.outputs, kIdentifyChannels, kIdentifyChannels,
        blocks, options.ridge);
    IdentifiedModel model;
    model.sample_period_s = records.sample_period_s;
    model.num_samples = records.num_samples;
    model.relative_degrees = degrees;
    model.blocks = estimate.blocks;
    text = FormatIdentifiedModel(
        model, IdentifyDetailsJson(options, records, estimate).dump());
    summary = fmt::format(
        "identified: N = {} samples of {} s, {} Markov blocks ({} s of "
        "impulse response) from {} trials ({}), ridge {:.3g} relative "
        "({:.3g} absolute)\n"
        "fit: relative residual {:.3g} (roll {:.3g}, pitch {:.3g}, yaw "
        "{:.3g}); {} equations for {} unknowns per output; rank {} of {}, "
        "condition {:.3g}\n",
        records.num_samples, records.sample_period_s, blocks,
        blocks * records.sample_period_s, records.inputs.size(), records.kind,
        options.ridge, estimate.ridge, estimate.relative_residual,
        estimate.relative_residual_per_output[0],
        estimate.relative_residual_per_output[1],
        estimate.relative_residual_per_output[2], estimate.equations,
        estimate.unknowns, estimate.numerical_rank, estimate.unknowns,
        estimate.condition_number);
    return kExitOk;
  });
  if (read != kExitOk) return read;
  return RunReportingErrors(err, kExitRuntimeFailure, [&] {
    WriteFileAtomically(options.output_file, text);
    out << summary << "written: " << options.output_file << "\n";
    return kExitOk;
  });
}

void AddIdentifyCommand(CommandSet& commands) {
  auto options = std::make_shared<IdentifyOptions>();
  CLI::App* command = commands.Add(
      "identify",
      "Estimate the controller's lifted model (Markov parameters) from trial "
      "records, for controller_model: {source: identified, file: FILE}",
      [options](CommandContext& context) {
        options->command_line = context.command_line;
        return IdentifyCommand(*options, context.laws, context.out,
                               context.err);
      });
  command
      ->add_option("SOURCE", options->sources,
                   "A run directory (its trial_NNN.csv), or two or more rig "
                   "logs in the `hbird learn` format (docs/rig.md)")
      ->required();
  command
      ->add_option("-o,--out", options->output_file,
                   "The model file to write (JSON)")
      ->required();
  command->add_flag("--overwrite", options->overwrite,
                    "Replace -o if it exists (never done without this)");
  command
      ->add_option("--ridge", options->ridge,
                   "Ridge regularisation relative to the mean diagonal of "
                   "Phi^T Phi")
      ->default_val(kDefaultIdentificationRidge);
  command->add_option("--blocks", options->blocks,
                      "Markov blocks estimated (impulse response truncated "
                      "after M samples); default N");
  command
      ->add_option("--relative-degrees", options->relative_degrees,
                   "Relative degree per output channel, 3 integers "
                   "(default 1 1 1)")
      ->expected(3);
  command->add_option("--sample-period-s", options->sample_period_s,
                      "Rig logs: the ILC sample period (s)");
  command->add_option("--samples", options->samples,
                      "Samples N of the model (rig logs: required; a run "
                      "directory: at most its N, default N)");
  commands.AddLawOptions(command);
}

}  // namespace hbird
