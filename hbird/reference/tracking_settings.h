// Where tracking matters (point-to-point ILC, docs/point-to-point.md): per
// channel, instants (a time, a target angle, a weight) and windows (a time
// span, a weight). Without any, the whole trial is tracked with weight 1 (the
// full-trajectory problem); with any, every sample they do not cover is free
// (weight 0) in every channel. A window over the whole trial tracks a
// channel throughout.
//
// On the lifted grid (lifted_model.h) the weight w is one number per lifted
// output sample: lifted sample n of channel c is recorded row n + r_c, time
// (n + r_c) Ts. An instant at t_s weights row round(t_s / Ts); a window
// weights the rows whose time lies in [from_s, to_s]. Weights that meet on a
// sample add.
#ifndef HBIRD_REFERENCE_TRACKING_SETTINGS_H_
#define HBIRD_REFERENCE_TRACKING_SETTINGS_H_

#include <Eigen/Dense>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace hbird {

struct TrackingPoint {
  double t_s = 0.0;  // on the ILC sample grid, in [r_c Ts, trial length]
  // The angle the channel must have at t_s, rad; nullopt: the reference's
  // r(t_s). A target replaces r at that sample (the error there is
  // target - y(t_s)); the inner PD loop never sees r, so nothing else moves.
  std::optional<double> target_rad;
  double weight = 1.0;  // >= 0

  bool operator==(const TrackingPoint&) const = default;
};

struct TrackingWindow {
  double from_s = 0.0;  // the window covers the samples in [from_s, to_s]
  double to_s = 0.0;
  double weight = 1.0;  // >= 0; the target is the reference

  bool operator==(const TrackingWindow&) const = default;
};

struct ChannelTracking {
  std::vector<TrackingPoint> points;
  std::vector<TrackingWindow> windows;

  bool operator==(const ChannelTracking&) const = default;
};

// Roll, pitch and yaw.
struct TrackingSettings {
  std::array<ChannelTracking, 3> channels;

  // True when some channel has a point or a window: the weighted problem.
  bool Active() const;
  bool operator==(const TrackingSettings&) const = default;
};

// The lifted sample of channel c that time t_s falls on, or nullopt when t_s
// is off the grid (more than 1e-9 of a sample away) or outside the lifted
// samples [r_c Ts, (N - 1 + r_c) Ts].
std::optional<int> LiftedSampleAt(double t_s, double sample_period_s,
                                  int relative_degree, int num_samples);

// The lifted tracking weight w (size 3 N, element n * 3 + c), all ones when
// `tracking` is not Active. Throws std::invalid_argument naming the key
// ("tracking.roll.points[1].t_s: ...") for an instant the channel's output
// cannot reach (before r_c Ts) or a window that covers no sample.
Eigen::VectorXd LiftedTrackingWeight(const TrackingSettings& tracking,
                                     double sample_period_s,
                                     const std::vector<int>& relative_degrees,
                                     int num_samples);

// Writes each instant's target_rad into the lifted reference (size 3 N).
void ApplyTrackingTargets(const TrackingSettings& tracking,
                          double sample_period_s,
                          const std::vector<int>& relative_degrees,
                          int num_samples, Eigen::VectorXd* lifted_reference);

// A problem the reader reports at a key: the key's path relative to
// `tracking` ("roll.points[0].t_s") and what was expected.
struct TrackingProblem {
  std::string key;
  std::string message;
};

// Checks what the reader can know before the model exists: every time
// inside [0, trial_length_s], instants on the sample grid and not two on
// one sample, from_s <= to_s. nullopt if valid.
std::optional<TrackingProblem> CheckTracking(const TrackingSettings& tracking,
                                             double sample_period_s,
                                             double trial_length_s);

}  // namespace hbird

#endif  // HBIRD_REFERENCE_TRACKING_SETTINGS_H_
