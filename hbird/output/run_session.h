// One campaign writing one run directory, around the campaign itself: the
// directory's lock for the whole run (one writer: base/directory_lock.h),
// the RunWriter opened with the first trial's results (an earlier run's
// results move aside only then, so a run that fails before them leaves
// them in place: previous_results.h), its summary finished, and the
// model's geometry beside the states for the report's 3D replay.
#ifndef HBIRD_OUTPUT_RUN_SESSION_H_
#define HBIRD_OUTPUT_RUN_SESSION_H_

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hbird/base/directory_lock.h"
#include "hbird/laws/law_registry.h"
#include "hbird/output/run_writer.h"
#include "hbird/scenario/scenario.h"
#include "hbird/trial/campaign.h"

namespace hbird {

class RunSession {
 public:
  // Takes the lock of scenario.output.directory; busy or unwritable:
  // OutputError. `scenario` must outlive the session.
  RunSession(const Scenario& scenario, std::vector<PluginRecord> plugins);

  // Told, once, where an earlier run's results were moved.
  void OnPreviousResultsMoved(std::function<void(const std::string& directory,
                                                 const std::string& moved_to)>
                                  callback) {
    on_previous_results_ = std::move(callback);
  }

  // The first call opens the writer (the directory is created and any
  // earlier results moved aside then). Throws OutputError.
  void AddTrial(const TrialRecord& record, const TrialMetrics& metrics);

  // summary.json marked finished with `result` (opening the writer if no
  // trial was added). Throws OutputError.
  void Finish(const CampaignResult& result, double total_elapsed_s);

  // The campaign stopped on `message` (an exception): if the writer is open,
  // summary.json says so (output/run_writer.h Fail); a run that failed
  // before its first trial's results writes nothing. Never throws: the
  // original error is the one to report.
  void Fail(const std::string& message, double total_elapsed_s) noexcept;

  // model_geometry.json (plant/model_geometry.h) of the scenario's stand.
  // Throws ModelError or OutputError; the run's other files stay.
  void WriteModelGeometry() const;

  // Whether the writer is open (a trial's results, or Finish, came).
  bool started() const { return writer_.has_value(); }
  // Valid once started().
  const RunWriter& writer() const { return *writer_; }
  const std::string& directory() const { return scenario_.output.directory; }

 private:
  void Open();

  const Scenario& scenario_;
  std::vector<PluginRecord> plugins_;
  DirectoryLock lock_;
  std::optional<RunWriter> writer_;
  std::function<void(const std::string&, const std::string&)>
      on_previous_results_;
};

}  // namespace hbird

#endif  // HBIRD_OUTPUT_RUN_SESSION_H_
