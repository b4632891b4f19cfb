// Frames of recorded trials, replayed from their qpos (no re-simulation):
// the stand and the Hummingbird, a translucent ghost at the reference
// attitude, a title saying which trial it is (before or after learning),
// the numbers, a legend of the colours, two inset plots (attitude, and the
// error on its own axis, with a time cursor: inset_plots.h) and the
// disturbance as an arrow above the hub. One or two panes (side by side)
// per frame; pane_layout.h places the parts.
#ifndef HBIRD_RENDER_TRIAL_RENDERER_H_
#define HBIRD_RENDER_TRIAL_RENDERER_H_

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hbird/plant/mujoco_handles.h"
#include "hbird/render/inset_plots.h"
#include "hbird/render/offscreen_context.h"
#include "hbird/render/pane_layout.h"
#include "hbird/scenario/scenario.h"
#include "hbird/trial/trial_record.h"

namespace hbird {

// What every pane's text names.
struct VideoLabels {
  std::string scenario;
  std::string law;
  int trials_total = 0;
};

// What a frame draws; tests switch parts off to measure the others.
struct FrameContent {
  bool body = true;
  bool ghost = true;
  bool overlay = true;  // title, numbers and colour legend
  bool plot = true;
  bool disturbance = true;
  bool cursor = true;  // the plots' time cursor
};

// A recorded trial prepared for replay: interpolation in time, the running
// error and the scale of the disturbance arrow.
class TrialReplay {
 public:
  // `record` must outlive this. Throws RenderError if it has no qpos.
  explicit TrialReplay(const TrialRecord& record);

  struct Sample {
    std::vector<double> qpos;             // interpolated (quaternions nlerp'd)
    std::array<double, 3> reference_rad;  // roll, pitch, yaw
    std::array<double, 3> output_rad;
    std::array<double, 3> error_rad;           // reference - output, at t
    std::array<double, 3> error_2norm_so_far;  // over samples up to t, rad
    std::array<double, 6> wrench;              // world force (N), torque (N m)
    std::size_t sample_index = 0;              // last sample at or before t
  };
  Sample At(double time_s) const;

  const TrialRecord& record() const { return record_; }
  double max_force_n() const { return max_force_n_; }
  double max_torque_nm() const { return max_torque_nm_; }

 private:
  const TrialRecord& record_;
  Eigen::MatrixXd cumulative_error_sq_;  // S x 3
  double max_force_n_ = 0.0;
  double max_torque_nm_ = 0.0;
};

// Renders frames of the stand model. Owns its GL context: create, use and
// destroy it in one thread (one renderer per thread renders in parallel).
class TrialRenderer {
 public:
  // Throws RenderError for an unknown camera, a body or joint the model
  // lacks, or a resolution the GL context cannot give.
  TrialRenderer(const mjModel* model, const RenderSettings& settings,
                VideoLabels labels);
  ~TrialRenderer();
  TrialRenderer(const TrialRenderer&) = delete;
  TrialRenderer& operator=(const TrialRenderer&) = delete;

  // The frame at `time_s` with one pane per trial (1 or 2, left to right),
  // packed RGB with row 0 at the bottom, width x height x 3 bytes.
  void RenderFrame(std::span<const TrialReplay* const> panes, double time_s,
                   const FrameContent& content, std::vector<std::uint8_t>* rgb);

  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }
  // Where pane `index` of `count` puts its parts (for tests and benches).
  PaneLayout LayoutOfPane(int index, int count, bool disturbance) const;
  const mjrContext& mujoco_context() const { return *context_.context(); }

 private:
  struct SceneDeleter {
    void operator()(mjvScene* scene) const;
  };

  void RenderPane(const TrialReplay& pane, const TrialReplay::Sample& sample,
                  double time_s, const mjrRect& viewport,
                  const std::vector<int>& channels,
                  const std::array<double, 2>& range_rad,
                  const FrameContent& content);
  void AddGhost(const TrialReplay::Sample& sample);
  void AddDisturbanceArrow(const TrialReplay& pane,
                           const TrialReplay::Sample& sample);
  void RemoveBody();
  void DrawText(const TrialReplay::Sample& sample, const TrialReplay& pane,
                double time_s, const mjrRect& viewport,
                const std::vector<int>& channels);
  enum class ArrowKind { kNone, kForce, kTorque };
  void DrawLegend(const mjrRect& legend, ArrowKind arrow);

  const mjModel* model_;
  RenderSettings settings_;
  VideoLabels labels_;
  int width_px_;
  int height_px_;
  int body_id_ = -1;
  int ball_qpos_address_ = -1;
  std::vector<int> body_geoms_;
  UniqueMjData data_;
  UniqueMjData ghost_data_;  // the body at the reference attitude
  OffscreenContext context_;
  std::unique_ptr<mjvScene, SceneDeleter> scene_;
  mjvOption option_;
  mjvCamera camera_;
  InsetPlots plots_;
};

// Number of frames of a trial of `duration_s` at `fps`: frame i shows
// simulation time i / fps.
int FrameCount(double duration_s, int fps);

}  // namespace hbird

#endif  // HBIRD_RENDER_TRIAL_RENDERER_H_
