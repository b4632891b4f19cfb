#include "hbird/output/run_session.h"

#include <filesystem>
#include <utility>

#include "hbird/base/atomic_file.h"
#include "hbird/plant/model_geometry.h"

namespace hbird {

RunSession::RunSession(const Scenario& scenario,
                       std::vector<PluginRecord> plugins)
    : scenario_(scenario),
      plugins_(std::move(plugins)),
      lock_(scenario.output.directory) {}

void RunSession::Open() {
  if (writer_) return;
  writer_.emplace(scenario_, scenario_.output.directory, plugins_);
  if (writer_->previous_results() && on_previous_results_) {
    on_previous_results_(writer_->directory(), *writer_->previous_results());
  }
}

void RunSession::AddTrial(const TrialRecord& record,
                          const TrialMetrics& metrics) {
  Open();
  writer_->AddTrial(record, metrics);
}

void RunSession::Finish(const CampaignResult& result, double total_elapsed_s) {
  Open();
  writer_->Finish(result, total_elapsed_s);
}

void RunSession::Fail(const std::string& message,
                      double total_elapsed_s) noexcept {
  if (!writer_) return;
  try {
    writer_->Fail(message, total_elapsed_s);
  } catch (...) {  // the write's own failure: the caller reports the first
  }
}

void RunSession::WriteModelGeometry() const {
  WriteFileAtomically(
      (std::filesystem::path(scenario_.output.directory) / kModelGeometryFile)
          .string(),
      ModelGeometryJsonOf(scenario_.plant));
}

}  // namespace hbird
