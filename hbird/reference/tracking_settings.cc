#include "hbird/reference/tracking_settings.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "hbird/base/channels.h"

namespace hbird {
namespace {

// A time this close to a sample (relative to one sample) is on it; the
// same tolerance timing.sample_period_s is checked with.
constexpr double kGridTolerance = 1e-9;

std::string PointKey(int channel, std::size_t i, const char* key) {
  return fmt::format("{}.points[{}].{}", kChannelNames[channel], i, key);
}
std::string WindowKey(int channel, std::size_t i, const char* key) {
  return fmt::format("{}.windows[{}].{}", kChannelNames[channel], i, key);
}

// The first and last lifted samples of channel c inside [from_s, to_s]
// (first > last when none is).
std::pair<int, int> LiftedSpan(const TrackingWindow& window, double ts,
                               int degree, int num_samples) {
  const double tolerance = kGridTolerance;
  const int first_row =
      static_cast<int>(std::ceil(window.from_s / ts - tolerance));
  const int last_row = static_cast<int>(std::floor(window.to_s / ts + tolerance));
  return {std::max(first_row - degree, 0),
          std::min(last_row - degree, num_samples - 1)};
}

}  // namespace

bool TrackingSettings::Active() const {
  for (const ChannelTracking& channel : channels) {
    if (!channel.points.empty() || !channel.windows.empty()) return true;
  }
  return false;
}

std::optional<int> LiftedSampleAt(double t_s, double sample_period_s,
                                  int relative_degree, int num_samples) {
  const double rows = t_s / sample_period_s;
  const double row = std::round(rows);
  if (!(std::abs(rows - row) <= kGridTolerance * std::max(1.0, row))) {
    return std::nullopt;
  }
  const double n = row - relative_degree;
  if (!(n >= 0 && n < num_samples)) return std::nullopt;
  return static_cast<int>(n);
}

Eigen::VectorXd LiftedTrackingWeight(const TrackingSettings& tracking,
                                     double sample_period_s,
                                     const std::vector<int>& relative_degrees,
                                     int num_samples) {
  const int channels = static_cast<int>(tracking.channels.size());
  if (!tracking.Active()) {
    return Eigen::VectorXd::Ones(static_cast<Eigen::Index>(num_samples) *
                                 channels);
  }
  if (static_cast<int>(relative_degrees.size()) != channels) {
    throw std::invalid_argument("tracking: expected one relative degree per "
                                "channel");
  }
  Eigen::VectorXd weight =
      Eigen::VectorXd::Zero(static_cast<Eigen::Index>(num_samples) * channels);
  for (int c = 0; c < channels; ++c) {
    const ChannelTracking& channel = tracking.channels[c];
    const int degree = relative_degrees[c];
    for (std::size_t i = 0; i < channel.points.size(); ++i) {
      const TrackingPoint& point = channel.points[i];
      const std::optional<int> n =
          LiftedSampleAt(point.t_s, sample_period_s, degree, num_samples);
      if (!n) {
        throw std::invalid_argument(fmt::format(
            "tracking.{}: expected a time the {} output can reach, from "
            "{} s (its relative degree {} x sample_period_s {} s) to {} s, "
            "got {} s",
            PointKey(c, i, "t_s"), kChannelNames[c], degree * sample_period_s,
            degree, sample_period_s,
            (num_samples - 1 + degree) * sample_period_s, point.t_s));
      }
      weight[static_cast<Eigen::Index>(*n) * channels + c] += point.weight;
    }
    for (std::size_t i = 0; i < channel.windows.size(); ++i) {
      const auto [first, last] = LiftedSpan(channel.windows[i], sample_period_s,
                                            degree, num_samples);
      if (first > last) {
        throw std::invalid_argument(fmt::format(
            "tracking.{}: expected a window covering at least one sample the "
            "{} output can reach (from {} s), got [{}, {}] s",
            WindowKey(c, i, "from_s"), kChannelNames[c],
            degree * sample_period_s, channel.windows[i].from_s,
            channel.windows[i].to_s));
      }
      for (int n = first; n <= last; ++n) {
        weight[static_cast<Eigen::Index>(n) * channels + c] +=
            channel.windows[i].weight;
      }
    }
  }
  return weight;
}

void ApplyTrackingTargets(const TrackingSettings& tracking,
                          double sample_period_s,
                          const std::vector<int>& relative_degrees,
                          int num_samples, Eigen::VectorXd* lifted_reference) {
  const int channels = static_cast<int>(tracking.channels.size());
  for (int c = 0; c < channels && tracking.Active(); ++c) {
    for (const TrackingPoint& point : tracking.channels[c].points) {
      if (!point.target_rad) continue;
      const std::optional<int> n = LiftedSampleAt(
          point.t_s, sample_period_s, relative_degrees[c], num_samples);
      // LiftedTrackingWeight refuses an unreachable instant first.
      if (n) (*lifted_reference)[static_cast<Eigen::Index>(*n) * channels + c] =
          *point.target_rad;
    }
  }
}

std::optional<TrackingProblem> CheckTracking(const TrackingSettings& tracking,
                                             double sample_period_s,
                                             double trial_length_s) {
  const double ts = sample_period_s;
  for (int c = 0; c < static_cast<int>(tracking.channels.size()); ++c) {
    const ChannelTracking& channel = tracking.channels[c];
    std::vector<long long> rows;
    for (std::size_t i = 0; i < channel.points.size(); ++i) {
      const double t = channel.points[i].t_s;
      if (!(t >= 0 && t <= trial_length_s * (1 + kGridTolerance))) {
        return TrackingProblem{
            PointKey(c, i, "t_s"),
            fmt::format("expected a time in [0, timing.trial_length_s = {}] "
                        "s, got {}",
                        trial_length_s, t)};
      }
      const double samples = t / ts;
      const double row = std::round(samples);
      if (std::abs(samples - row) > kGridTolerance * std::max(1.0, row)) {
        return TrackingProblem{
            PointKey(c, i, "t_s"),
            fmt::format("expected a time on the sample grid (a multiple of "
                        "timing.sample_period_s = {} s), got {} s ({:.9g} "
                        "samples; nearest {:.9g} s or {:.9g} s)",
                        ts, t, samples, std::floor(samples) * ts,
                        std::ceil(samples) * ts)};
      }
      const long long this_row = static_cast<long long>(row);
      for (std::size_t j = 0; j < rows.size(); ++j) {
        if (rows[j] == this_row) {
          return TrackingProblem{
              PointKey(c, i, "t_s"),
              fmt::format("expected one instant per sample, got {} s again "
                          "(points[{}] is on the same sample)",
                          t, j)};
        }
      }
      rows.push_back(this_row);
    }
    for (std::size_t i = 0; i < channel.windows.size(); ++i) {
      const TrackingWindow& window = channel.windows[i];
      for (const auto& [key, t] :
           {std::pair<const char*, double>{"from_s", window.from_s},
            {"to_s", window.to_s}}) {
        if (!(t >= 0 && t <= trial_length_s * (1 + kGridTolerance))) {
          return TrackingProblem{
              WindowKey(c, i, key),
              fmt::format("expected a time in [0, timing.trial_length_s = "
                          "{}] s, got {}",
                          trial_length_s, t)};
        }
      }
      if (!(window.from_s <= window.to_s)) {
        return TrackingProblem{
            WindowKey(c, i, "to_s"),
            fmt::format("expected to_s >= from_s = {} s, got {} s",
                        window.from_s, window.to_s)};
      }
      if (std::floor(window.to_s / ts + kGridTolerance) <
          std::ceil(window.from_s / ts - kGridTolerance)) {
        return TrackingProblem{
            WindowKey(c, i, "to_s"),
            fmt::format("expected a window holding at least one sample "
                        "(every {} s), got [{}, {}] s",
                        ts, window.from_s, window.to_s)};
      }
    }
  }
  return std::nullopt;
}

}  // namespace hbird
