// The data the report's 3D replay plays, read from a run directory's files
// (model_geometry.json, trial_NNN.csv, summary.json): the model's geometry
// and, per trial, qpos, the reference attitude and the disturbance force at
// the ILC sample rate, each column quantised to 16 bits (scale = its
// largest magnitude / 32767, so the error is below 1.6e-5 of that; a
// quaternion's components are within 1.6e-5) and base64-encoded. The
// player interpolates between samples. About 2.7 bytes of page per
// sample and value: a 16-trial, 1000-sample run is about 430 kB.
#ifndef HBIRD_REPORT_REPLAY_DATA_H_
#define HBIRD_REPORT_REPLAY_DATA_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hbird {

struct ReplayData {
  nlohmann::json json;  // what replay_app.js reads; null when `problem`
  std::string problem;  // why there is no replay (missing files), or ""
  std::vector<std::string> notes;  // trials left out and why
};

// `summary` is the run's summary.json (its "events" label the trials).
ReplayData ReadReplayData(const std::string& directory,
                          const nlohmann::json& summary);

// A column quantised as the replay stores it: {"count": columns, "scale":
// [per column], "data": base64 of int16 little-endian, sample-major}.
// `columns[j][n]` is column j at sample n. Exposed for tests.
nlohmann::json QuantisedColumns(
    const std::vector<std::vector<double>>& columns);

// JSON text safe inside <script type="application/json">: '<', '>' and
// '&' written as \u escapes, so no user string can close the element.
std::string ScriptSafeJson(const nlohmann::json& value);

}  // namespace hbird

#endif  // HBIRD_REPORT_REPLAY_DATA_H_
