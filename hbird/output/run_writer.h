// The run directory of one campaign, written as trials finish:
//
//   scenario.yaml    resolved scenario (EmitResolved, without output.directory)
//   summary.json     per-trial metrics and provenance; rewritten, always valid
//   trials.csv       one row per trial
//   trial_NNN.csv    time series of trial NNN (if output.time_series)
//   timing.json      wall times (the only file that differs between reruns)
//
// Every file is replaced atomically. Numbers are written in their shortest
// exact form, so the same scenario and seed give byte-identical files (all
// but timing.json).
#ifndef HBIRD_OUTPUT_RUN_WRITER_H_
#define HBIRD_OUTPUT_RUN_WRITER_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hbird/base/atomic_file.h"
#include "hbird/laws/law_registry.h"
#include "hbird/scenario/scenario.h"
#include "hbird/trial/campaign.h"
#include "hbird/trial/trial_record.h"

namespace hbird {

struct Provenance {
  std::string hbird_version;    // hbird::kVersion
  std::string mujoco_version;   // MujocoVersion() (plant/mujoco_messages.h)
  std::string scenario_sha256;  // of scenario.yaml as written
  std::uint64_t seed = 0;
  std::vector<PluginRecord> plugins;  // law plugins loaded (path, SHA-256)
  // Of the MJCF file (plant.model_file), which the resolved scenario may
  // name only by its bare name (scenario/shipped_files.h).
  std::string model_sha256;
};

class RunWriter {
 public:
  // Creates `directory` (and its parents), moves the results of an earlier
  // run there aside to DIR.prev-<timestamp> (previous_results.h), and
  // writes scenario.yaml, an empty summary.json, trials.csv and
  // timing.json. Throws OutputError naming the path that could not be
  // written. Construct it when the first results are ready, so a run that
  // fails before them leaves the earlier results in place. `plugins` (the
  // registry's) go into the provenance.
  RunWriter(const Scenario& scenario, std::string directory,
            std::vector<PluginRecord> plugins = {});

  // Writes trial_NNN.csv (if enabled) and rewrites trials.csv, summary.json
  // and timing.json. Throws std::invalid_argument if the record's matrices
  // do not have one row per time sample (S x 3; disturbance S x 6 and qpos
  // S x nq, or empty), OutputError if writing fails.
  void AddTrial(const TrialRecord& record, const TrialMetrics& metrics);

  // Marks the campaign finished (divergence, warnings, relative degrees) in
  // summary.json and records the total wall time in timing.json.
  void Finish(const CampaignResult& result, double total_elapsed_s);

  // Marks the campaign stopped by an error (a plugin law that threw, a
  // MuJoCo error, a failed write): summary.json's "stopped" says so with
  // `message`, the trials so far stay. Throws OutputError.
  void Fail(const std::string& message, double total_elapsed_s);

  const std::string& directory() const { return directory_; }
  std::string summary_path() const;
  const Provenance& provenance() const { return provenance_; }
  // Where the earlier run's results were moved, if there were any.
  const std::optional<std::string>& previous_results() const {
    return previous_results_;
  }

 private:
  struct TrialEntry {
    TrialMetrics metrics;
    std::string divergence_reason;
    std::string mujoco_warning;  // trial_record.h
    double mujoco_warning_time_s = 0.0;
    std::vector<std::uint64_t> disturbance_seeds;
    std::uint64_t measurement_seed = 0;
  };

  std::string PathOf(const std::string& file_name) const;
  std::string TrialFileName(int trial) const;
  void WriteSummary() const;
  void WriteTrialsCsv() const;
  void WriteTiming() const;

  std::string directory_;
  std::optional<std::string> previous_results_;
  std::string scenario_name_;
  std::string law_name_;
  int planned_trials_ = 0;
  bool time_series_ = true;
  std::vector<EventSettings> events_;
  bool weighted_ = false;  // scenario.tracking.Active()
  Provenance provenance_;
  std::vector<TrialEntry> trials_;
  std::string trials_csv_;  // header and rows so far (rewritten each trial)
  bool finished_ = false;
  std::string error_message_;  // Fail's; empty if none
  CampaignResult result_;
  double total_elapsed_s_ = -1.0;  // < 0 until Finish
};

}  // namespace hbird

#endif  // HBIRD_OUTPUT_RUN_WRITER_H_
