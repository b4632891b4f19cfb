// Point-to-point ILC on a plant that is its own model: only chosen samples
// (instants) or stretches (windows) are tracked, through the tracking weight
// of a TaskLiftedModel. The theory (Freeman et al., IEEE TCST 2011): the
// point errors go to zero, norm-optimal ILC from u = 0 converges to the
// minimum-norm input that meets the points, which uses less input than
// learning the whole trajectory; the dense and Riccati solvers agree.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "hbird/ilc/analytic_model.h"
#include "hbird/ilc/lifted_model.h"
#include "hbird/ilc/task_lifted_model.h"
#include "hbird/laws/law_registry.h"

namespace hbird {
namespace {

constexpr int kP2pSamples = 60;
constexpr int kP2pChannels = 3;

DiscreteLinearModel P2pStand() {
  PdGains gains;
  gains.kp_nm_per_rad = {0.5, 0.5, 0.8};
  gains.kd_nms_per_rad = {0.05, 0.05, 0.08};
  return AnalyticAttitudeModel(AnalyticStandParameters{}, gains, 0.001, 0.01,
                               AnalyticDiscretisation::kZeroOrderHold);
}

// A smooth full reference per channel (what full-trajectory learning tracks);
// the points below sit on it, so both problems ask for the same angles there.
Eigen::VectorXd P2pReference() {
  Eigen::VectorXd r(kP2pSamples * kP2pChannels);
  for (int n = 0; n < kP2pSamples; ++n) {
    for (int c = 0; c < kP2pChannels; ++c) {
      r(n * kP2pChannels + c) =
          0.1 * (c + 1) *
          std::sin(2 * std::numbers::pi * (n + 1) / kP2pSamples);
    }
  }
  return r;
}

// Weight 1 at samples 14, 29, 44 and 59 of every channel (the inspection
// instants), zero elsewhere.
Eigen::VectorXd InstantWeights() {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(kP2pSamples * kP2pChannels);
  for (int n : {14, 29, 44, 59}) {
    for (int c = 0; c < kP2pChannels; ++c) w(n * kP2pChannels + c) = 1.0;
  }
  return w;
}

// Rows of the selection P (the samples with w > 0).
std::vector<int> SelectedRows(const Eigen::VectorXd& w) {
  std::vector<int> rows;
  for (int i = 0; i < w.size(); ++i) {
    if (w(i) > 0) rows.push_back(i);
  }
  return rows;
}

std::unique_ptr<LearningLaw> P2pLaw(
    const std::string& name,
    const std::map<std::string, std::vector<double>>& settings) {
  return LawRegistry::Builtin().Create(name, settings, kP2pChannels);
}

struct P2pRun {
  std::vector<double> point_errors;  // ||S e_k||, k = 1..trials
  Eigen::VectorXd input;             // u after the last update
};

// Trials on the plant itself; the law is handed e_w = S e as the campaign
// does.
P2pRun Learn(LearningLaw* law, const TaskLiftedModel& task,
             const Eigen::VectorXd& reference, int trials) {
  P2pRun run;
  law->Reset(task);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(task.input_size());
  for (int k = 1; k <= trials; ++k) {
    const Eigen::VectorXd e = reference - task.base().Apply(u);
    const Eigen::VectorXd weighted = task.Weighted(e);
    run.point_errors.push_back(weighted.norm());
    u = law->Update(u, weighted);
  }
  run.input = u;
  return run;
}

class PointToPoint : public ::testing::Test {
 protected:
  StateSpaceLiftedModel plant_{P2pStand(), kP2pSamples, {1, 1, 1}};
  Eigen::VectorXd reference_ = P2pReference();
  TaskLiftedModel instants_{plant_, InstantWeights()};
};

TEST_F(PointToPoint, PointErrorsVanishWithinFiveTrials) {
  for (double solver : {0.0, 1.0}) {
    auto law = P2pLaw("norm-optimal", {{"r", {1e-9}}, {"solver", {solver}}});
    const P2pRun run = Learn(law.get(), instants_, reference_, 5);
    EXPECT_LT(run.point_errors[4], 1e-6 * run.point_errors[0])
        << "solver " << solver << ": " << run.point_errors[4] << " vs "
        << run.point_errors[0];
    // The weighted error never grows (du = 0 is always a candidate).
    for (int k = 1; k < 5; ++k) {
      EXPECT_LE(run.point_errors[k], run.point_errors[k - 1]);
    }
  }
}

TEST_F(PointToPoint, ConvergesToTheMinimumNormInputMeetingThePoints) {
  // Independent: u* = (PG)^+ P r, the minimum-R-norm solution (R = r I).
  const std::vector<int> rows = SelectedRows(InstantWeights());
  const Eigen::MatrixXd pg = plant_.ToDense()(rows, Eigen::all);
  const Eigen::VectorXd pr = reference_(rows);
  const Eigen::VectorXd minimum_norm =
      pg.transpose() * (pg * pg.transpose()).ldlt().solve(pr);
  ASSERT_LT((pg * minimum_norm - pr).norm(), 1e-9 * pr.norm());
  for (double solver : {0.0, 1.0}) {
    auto law = P2pLaw("norm-optimal", {{"r", {1e-6}}, {"solver", {solver}}});
    const P2pRun run = Learn(law.get(), instants_, reference_, 40);
    EXPECT_LT((run.input - minimum_norm).norm(), 1e-6 * minimum_norm.norm())
        << "solver " << solver;
  }
}

TEST_F(PointToPoint, UsesLessInputThanFullTrajectoryLearning) {
  auto p2p = P2pLaw("norm-optimal", {{"r", {1e-6}}, {"solver", {1.0}}});
  auto full = P2pLaw("norm-optimal", {{"r", {1e-6}}, {"solver", {1.0}}});
  const TaskLiftedModel everywhere(plant_, {});
  const P2pRun points = Learn(p2p.get(), instants_, reference_, 40);
  const P2pRun whole = Learn(full.get(), everywhere, reference_, 100);
  // Both meet the points (the whole trajectory includes them)...
  const Eigen::VectorXd at_points_whole =
      instants_.Weighted(reference_ - plant_.Apply(whole.input));
  EXPECT_LT(points.point_errors.back(), 1e-6 * points.point_errors[0]);
  EXPECT_LT(at_points_whole.norm(), 1e-2 * points.point_errors[0]);
  // ... and the minimum-norm one needs less than half the input energy here.
  EXPECT_LT(points.input.squaredNorm(), 0.5 * whole.input.squaredNorm())
      << points.input.squaredNorm() << " vs " << whole.input.squaredNorm();
}

TEST_F(PointToPoint, DenseAndRiccatiSolversAgreeOnWindows) {
  // Weighted windows on two channels, unequal weights, yaw free.
  Eigen::VectorXd w = Eigen::VectorXd::Zero(kP2pSamples * kP2pChannels);
  for (int n = 10; n < 25; ++n) w(n * kP2pChannels + 0) = 2.0;
  for (int n = 30; n < 55; ++n) w(n * kP2pChannels + 1) = 0.5;
  const TaskLiftedModel windows(plant_, w);
  auto dense = P2pLaw("norm-optimal", {{"r", {1e-5}}, {"solver", {0.0}}});
  auto riccati = P2pLaw("norm-optimal", {{"r", {1e-5}}, {"solver", {1.0}}});
  dense->Reset(windows);
  riccati->Reset(windows);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(plant_.input_size());
  for (int k = 0; k < 4; ++k) {
    const Eigen::VectorXd e = windows.Weighted(reference_ - plant_.Apply(u));
    const Eigen::VectorXd from_dense = dense->Update(u, e);
    const Eigen::VectorXd from_riccati = riccati->Update(u, e);
    EXPECT_LT((from_dense - from_riccati).norm(), 1e-9 * from_dense.norm())
        << "update " << k;
    // And both are the weighted normal equations, solved independently.
    const Eigen::MatrixXd g = plant_.ToDense();
    const Eigen::MatrixXd normal =
        1e-5 * Eigen::MatrixXd::Identity(g.cols(), g.cols()) +
        g.transpose() * w.asDiagonal() * g;
    const Eigen::VectorXd du = normal.ldlt().solve(
        g.transpose() * w.asDiagonal() * (reference_ - plant_.Apply(u)));
    EXPECT_LT((from_riccati - u - du).norm(), 1e-8 * du.norm());
    u = from_riccati;
  }
}

TEST_F(PointToPoint, GradientLearnsTheWeightedError) {
  auto law = P2pLaw("gradient", {});
  law->Reset(instants_);
  const Eigen::VectorXd w = InstantWeights();
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(plant_.input_size());
  const Eigen::VectorXd e = reference_ - plant_.Apply(u);
  // u+ = u + beta G^T W e, with beta = 1 / sigma_max(S G)^2.
  const Eigen::VectorXd step = law->Update(u, instants_.Weighted(e)) - u;
  const Eigen::VectorXd direction =
      plant_.ToDense().transpose() * (w.cwiseProduct(e));
  const double beta = law->last_gain();
  EXPECT_LT((step - beta * direction).norm(), 1e-12 * step.norm());
  const Eigen::MatrixXd sg = instants_.ToDense();
  const double sigma =
      Eigen::JacobiSVD<Eigen::MatrixXd>(sg).singularValues()(0);
  EXPECT_NEAR(beta * sigma * sigma, 1.0, 1e-5);
  // Monotone in the weighted norm, and the points are learnt.
  auto again = P2pLaw("gradient", {});
  const P2pRun run = Learn(again.get(), instants_, reference_, 200);
  for (std::size_t k = 1; k < run.point_errors.size(); ++k) {
    EXPECT_LE(run.point_errors[k], run.point_errors[k - 1] * (1 + 1e-12));
  }
  EXPECT_LT(run.point_errors.back(), 0.05 * run.point_errors[0]);
}

TEST_F(PointToPoint, UniformWeightIsThePlainLawBitForBit) {
  const TaskLiftedModel everywhere(plant_,
                                   Eigen::VectorXd::Ones(plant_.output_size()));
  for (const auto& [name, settings] : std::vector<
           std::pair<std::string, std::map<std::string, std::vector<double>>>>{
           {"norm-optimal", {}},
           {"norm-optimal", {{"solver", {1.0}}}},
           {"gradient", {}},
           {"gradient-optimal", {}}}) {
    auto plain = P2pLaw(name, settings);
    auto tasked = P2pLaw(name, settings);
    plain->Reset(plant_);
    tasked->Reset(everywhere);
    Eigen::VectorXd u = Eigen::VectorXd::Zero(plant_.input_size());
    for (int k = 0; k < 3; ++k) {
      const Eigen::VectorXd e = reference_ - plant_.Apply(u);
      const Eigen::VectorXd a = plain->Update(u, e);
      const Eigen::VectorXd b = tasked->Update(u, everywhere.Weighted(e));
      ASSERT_TRUE(a == b) << name << " update " << k;
      u = a;
    }
  }
}

TEST(TaskLiftedModel, RejectsBadWeightsAndLimits) {
  const StateSpaceLiftedModel plant(P2pStand(), 5, {1, 1, 1});
  Eigen::VectorXd w = Eigen::VectorXd::Ones(15);
  w(3) = -1;
  EXPECT_THROW(TaskLiftedModel(plant, w), std::invalid_argument);
  w(3) = std::nan("");
  EXPECT_THROW(TaskLiftedModel(plant, w), std::invalid_argument);
  EXPECT_THROW(TaskLiftedModel(plant, Eigen::VectorXd::Ones(14)),
               std::invalid_argument);
  EXPECT_THROW(TaskLiftedModel(plant, {}, Eigen::Vector3d(0, 0, 0),
                               Eigen::Vector3d(1, 0, 1)),
               std::invalid_argument);
}

}  // namespace
}  // namespace hbird
