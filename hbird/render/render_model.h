// The stand's model as `hbird render` draws it, checked before any frame:
// loaded through plant's bounded loader, the camera the settings name
// looked up, and each recorded trial checked to replay as recorded. The
// command layer sees only this, never MuJoCo.
#ifndef HBIRD_RENDER_RENDER_MODEL_H_
#define HBIRD_RENDER_RENDER_MODEL_H_

#include <string>

#include "hbird/plant/mujoco_handles.h"
#include "hbird/scenario/scenario.h"
#include "hbird/trial/trial_record.h"

namespace hbird {

class RenderModel {
 public:
  // Throws ModelError (plant.h: bad input) naming the file.
  static RenderModel Load(const std::string& model_file);

  // "free" or a camera of the MJCF; otherwise ModelError listing them.
  void CheckCamera(const std::string& camera) const;

  // A trial file that would replay wrongly is refused (RunDirectoryError
  // naming `path`): cut short (even at a line boundary), a time column off
  // the sample grid, qpos not of the model's width, or a non-finite pose.
  void CheckRenderable(const TrialRecord& record, const Scenario& scenario,
                       const std::string& path) const;

  const mjModel* get() const { return model_.get(); }

 private:
  explicit RenderModel(UniqueMjModel model) : model_(std::move(model)) {}
  UniqueMjModel model_;
};

}  // namespace hbird

#endif  // HBIRD_RENDER_RENDER_MODEL_H_
