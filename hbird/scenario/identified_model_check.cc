// controller_model.source identified (scenario_schema.h): the file is read
// with the scenario, as a csv reference is, so a run never starts on a model
// it could not read, and the resolved scenario records the file's hash.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "hbird/scenario/identified_model_file.h"
#include "hbird/scenario/scenario_reader.h"
#include "hbird/scenario/scenario_schema.h"

namespace hbird {

void ReadIdentifiedControllerModel(Scenario* scenario, const Checker& checker) {
  ControllerModelSettings& model = scenario->controller_model;
  const NodeRef source = checker.Ref("controller_model.source");
  const NodeRef file = checker.Ref("controller_model.file");
  const NodeRef sha = checker.Ref("controller_model.file_sha256");
  if (model.source != ModelSource::kIdentified) {
    // An empty value is the default, written out (--set KEY="").
    if (!model.file.empty() || !model.file_sha256.empty()) {
      checker.Fail(!model.file.empty() ? file : sha,
                   "expected only with controller_model.source: identified "
                   "(the file of `hbird identify`)");
    }
    return;
  }
  if (model.file.empty()) {
    checker.Fail(file.present ? file : source,
                 "expected controller_model.file: the file `hbird identify` "
                 "wrote (source identified reads its model from it)");
  }
  std::filesystem::path path(model.file);
  if (path.is_relative()) path = checker.scenario_dir() / path;
  const std::string name = path.lexically_normal().string();
  auto identified = std::make_shared<IdentifiedModel>();
  try {
    *identified = ReadIdentifiedModel(name);
  } catch (const IdentifiedModelError& error) {
    checker.Fail(file, error.what());
  }
  if (!model.file_sha256.empty() && model.file_sha256 != identified->sha256) {
    checker.Fail(sha, fmt::format("{}: the file's SHA-256 is {}: it changed "
                                  "since this scenario was written",
                                  name, identified->sha256));
  }
  const double ts = scenario->timing.sample_period_s;
  if (std::abs(identified->sample_period_s - ts) > 1e-9 * ts) {
    const NodeRef period = checker.Ref("timing.sample_period_s");
    checker.Fail(period.present ? period : file,
                 fmt::format("expected the identified model's sample period, "
                             "{} s in {}, got {} s",
                             identified->sample_period_s, name, ts));
  }
  const long samples = std::lround(scenario->timing.trial_length_s / ts);
  if (samples != identified->num_samples) {
    const NodeRef length = checker.Ref("timing.trial_length_s");
    checker.Fail(length.present ? length : file,
                 fmt::format("expected the identified model's N = {} samples "
                             "({} s at {} s) in {}, got N = {}",
                             identified->num_samples,
                             identified->num_samples * ts, ts, name, samples));
  }
  model.file = name;
  model.file_sha256 = identified->sha256;
  model.identified = std::move(identified);
}

}  // namespace hbird
