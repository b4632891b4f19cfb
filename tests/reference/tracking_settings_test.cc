// The tracking weight on the lifted grid against positions worked out by
// hand: lifted sample n of channel c is recorded row n + r_c.
#include "hbird/reference/tracking_settings.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace hbird {
namespace {

using ::testing::HasSubstr;

constexpr double kTrackTs = 0.01;   // s
constexpr int kTrackSamples = 100;  // N: a 1 s trial

// The message of the invalid_argument LiftedTrackingWeight throws.
std::string TrackingWeightError(const TrackingSettings& tracking,
                                const std::vector<int>& degrees) {
  try {
    LiftedTrackingWeight(tracking, kTrackTs, degrees, kTrackSamples);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(TrackingWeightTest, NoTrackingIsTheWholeTrajectory) {
  const Eigen::VectorXd w =
      LiftedTrackingWeight({}, kTrackTs, {1, 2, 1}, kTrackSamples);
  ASSERT_EQ(w.size(), 3 * kTrackSamples);
  EXPECT_EQ(w, Eigen::VectorXd::Ones(3 * kTrackSamples));
}

TEST(TrackingWeightTest, InstantsAndWindowsLandOnTheirLiftedSamples) {
  TrackingSettings tracking;
  // roll (degree 1): t = 0.25 s is row 25, lifted sample 24.
  tracking.channels[0].points.push_back({0.25, std::nullopt, 2.0});
  // pitch (degree 2): window [0.5, 0.53] s holds rows 50..53, samples
  // 48..51; a point at row 50 inside it adds its weight.
  tracking.channels[1].windows.push_back({0.5, 0.53, 0.5});
  tracking.channels[1].points.push_back({0.5, 0.1, 1.0});
  const Eigen::VectorXd w =
      LiftedTrackingWeight(tracking, kTrackTs, {1, 2, 1}, kTrackSamples);
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(3 * kTrackSamples);
  expected[24 * 3 + 0] = 2.0;
  for (int n = 48; n <= 51; ++n) expected[n * 3 + 1] = 0.5;
  expected[48 * 3 + 1] += 1.0;
  EXPECT_EQ(w, expected);  // yaw: nothing named, so free
}

TEST(TrackingWeightTest, TargetsReplaceTheReferenceOnlyAtTheirInstants) {
  TrackingSettings tracking;
  tracking.channels[2].points.push_back({0.3, -0.2, 1.0});
  tracking.channels[0].points.push_back({0.4, std::nullopt, 1.0});
  Eigen::VectorXd reference = Eigen::VectorXd::LinSpaced(300, 0.0, 1.0);
  const Eigen::VectorXd before = reference;
  ApplyTrackingTargets(tracking, kTrackTs, {1, 1, 3}, kTrackSamples,
                       &reference);
  Eigen::VectorXd expected = before;
  expected[(30 - 3) * 3 + 2] = -0.2;  // yaw, degree 3: row 30 -> sample 27
  EXPECT_EQ(reference, expected);     // roll's point keeps r(t_s)
}

TEST(TrackingWeightTest, AnInstantBeforeTheOutputAnswersIsRefusedByKey) {
  TrackingSettings tracking;
  tracking.channels[1].points.push_back({0.0, 0.1, 1.0});
  tracking.channels[1].points.push_back({0.01, 0.1, 1.0});
  // Degree 2: rows 0 and 1 come before the first lifted sample.
  const std::string message = TrackingWeightError(tracking, {1, 2, 1});
  EXPECT_THAT(message, HasSubstr("pitch.points[0].t_s: expected a time the "
                                 "pitch output can reach, from 0.02 s"));
  tracking.channels[1].points.erase(tracking.channels[1].points.begin());
  EXPECT_THAT(TrackingWeightError(tracking, {1, 2, 1}),
              HasSubstr("pitch.points[0].t_s"));
  tracking.channels[1].points[0].t_s = 0.02;
  EXPECT_EQ(TrackingWeightError(tracking, {1, 2, 1}), "");
}

TEST(TrackingCheckTest, RefusesTimesOutsideTheTrialOrOffTheGrid) {
  const auto problem = [](const TrackingSettings& tracking) {
    const auto found = CheckTracking(tracking, kTrackTs, 1.0);
    return found ? found->key + ": " + found->message : std::string();
  };
  TrackingSettings tracking;
  tracking.channels[0].points.push_back({0.5, 0.1, 1.0});
  EXPECT_EQ(problem(tracking), "");
  tracking.channels[0].points[0].t_s = 0.505;
  EXPECT_THAT(problem(tracking),
              HasSubstr("roll.points[0].t_s: expected a time on the sample "
                        "grid"));
  tracking.channels[0].points[0].t_s = 1.01;
  EXPECT_THAT(problem(tracking), HasSubstr("expected a time in [0, "));
  tracking.channels[0].points[0].t_s = 0.5;
  tracking.channels[0].points.push_back({0.5 + 1e-12, 0.2, 1.0});
  EXPECT_THAT(problem(tracking),
              HasSubstr("roll.points[1].t_s: expected one instant per sample"));
  tracking.channels[0].points.pop_back();
  tracking.channels[2].windows.push_back({0.601, 0.609, 1.0});
  EXPECT_THAT(problem(tracking),
              HasSubstr("yaw.windows[0].to_s: expected a window holding at "
                        "least one sample"));
  tracking.channels[2].windows[0] = {0.7, 0.6, 1.0};
  EXPECT_THAT(problem(tracking), HasSubstr("expected to_s >= from_s"));
}

}  // namespace
}  // namespace hbird
