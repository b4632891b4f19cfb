#include "hbird/render/render_model.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <cmath>

#include "hbird/output/run_directory.h"
#include "hbird/plant/mjcf_loader.h"
#include "hbird/plant/plant.h"

namespace hbird {

RenderModel RenderModel::Load(const std::string& model_file) {
  return RenderModel(LoadMjcfModel(model_file));
}

void RenderModel::CheckCamera(const std::string& camera) const {
  const mjModel* model = model_.get();
  if (camera == "free" ||
      mj_name2id(model, mjOBJ_CAMERA, camera.c_str()) >= 0) {
    return;
  }
  std::string names;
  for (int i = 0; i < model->ncam; ++i) {
    const char* name = mj_id2name(model, mjOBJ_CAMERA, i);
    if (name != nullptr) names += std::string(name) + ", ";
  }
  throw ModelError(
      fmt::format("render.camera: no camera '{}' in the model (cameras: "
                  "{}free)",
                  camera, names));
}

void RenderModel::CheckRenderable(const TrialRecord& record,
                                  const Scenario& scenario,
                                  const std::string& path) const {
  const double ts = scenario.timing.sample_period_s;
  const long samples = std::lround(scenario.timing.trial_length_s / ts);
  const Eigen::Index rows = record.time_s.size();
  if (rows < samples) {
    throw RunDirectoryError(
        fmt::format("'{}': {} rows, expected at least {} (trial_length_s / "
                    "sample_period_s): the file is cut off",
                    path, rows, samples));
  }
  for (Eigen::Index n = 0; n < rows; ++n) {
    if (!(std::abs(record.time_s(n) - n * ts) <= 1e-6 * (1 + n * ts))) {
      throw RunDirectoryError(fmt::format(
          "'{}': row {}: t_s = {}, expected {} (one row per sample)", path,
          n + 2, record.time_s(n), n * ts));
    }
  }
  if (record.qpos.cols() != model_->nq) {
    throw RunDirectoryError(
        fmt::format("'{}': {} qpos columns, the model has nq = {}", path,
                    record.qpos.cols(), model_->nq));
  }
  for (Eigen::Index n = 0; n < rows; ++n) {
    for (Eigen::Index j = 0; j < record.qpos.cols(); ++j) {
      if (!std::isfinite(record.qpos(n, j))) {
        throw RunDirectoryError(fmt::format(
            "'{}': row {}: qpos_{} = {} is not finite (nothing to draw)", path,
            n + 2, j, record.qpos(n, j)));
      }
    }
  }
}

}  // namespace hbird
