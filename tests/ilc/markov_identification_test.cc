// Markov blocks from trial records against the model that made them: the
// identified lifted matrix equals DenseLiftedModel's (another construction
// of the same G) from noise-free records, whatever the repeating free
// response; with measurement noise the error shrinks as the data grows.
#include "hbird/ilc/markov_identification.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hbird/ilc/lifted_model.h"

namespace hbird {
namespace {

// A stable 4-state model, 2 inputs, 2 outputs, relative degree 1 each.
DiscreteLinearModel IdentificationModel() {
  DiscreteLinearModel m;
  m.a.resize(4, 4);
  m.a << 0.9, 0.1, 0, 0, -0.1, 0.85, 0.05, 0, 0, 0, 0.7, 0.2, 0, 0, -0.2, 0.6;
  m.b.resize(4, 2);
  m.b << 1, 0, 0.5, 0.2, 0, 1, 0.1, 0.4;
  m.c.resize(2, 4);
  m.c << 1, 0, 0.3, 0, 0, 0.2, 1, 0.5;
  m.sample_period_s = 0.02;
  return m;
}

struct Records {
  std::vector<Eigen::VectorXd> inputs, outputs;
};

// Trial 1 at u = 0, then random inputs; every trial has the same free
// response d, plus white noise of `noise` on the outputs.
Records Record(const Eigen::MatrixXd& g, int trials, double noise,
               unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> normal;
  Eigen::VectorXd d(g.rows());
  for (Eigen::Index i = 0; i < d.size(); ++i) d[i] = normal(random);
  Records r;
  for (int k = 0; k < trials; ++k) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(g.cols());
    if (k > 0) {
      for (Eigen::Index i = 0; i < u.size(); ++i) u[i] = normal(random);
    }
    Eigen::VectorXd y = g * u + d;
    for (Eigen::Index i = 0; i < y.size(); ++i) y[i] += noise * normal(random);
    r.inputs.push_back(u);
    r.outputs.push_back(y);
  }
  return r;
}

TEST(MarkovIdentificationTest, NoiseFreeRecordsGiveTheLiftedModelBack) {
  const int n = 40;
  const Eigen::MatrixXd g =
      DenseLiftedModel(IdentificationModel(), n, {1, 1}).matrix();
  // Three difference trials: 3N equations for the 2N unknowns per channel.
  const Records r = Record(g, 4, 0.0, 1);
  const MarkovEstimate e =
      EstimateMarkovBlocks(r.inputs, r.outputs, 2, 2, n, 0.0);
  const Eigen::MatrixXd identified = ToeplitzFromBlocks(e.blocks, n);
  EXPECT_LT((identified - g).norm() / g.norm(), 1e-9);
  EXPECT_LT(e.relative_residual, 1e-9);
  EXPECT_EQ(e.equations, 3 * n);
  EXPECT_EQ(e.unknowns, 2 * n);
  // Block by block within 1% of the Markov parameters C A^i B.
  for (int i = 0; i < 10; ++i) {
    const Eigen::MatrixXd truth = MarkovParameter(IdentificationModel(), i);
    EXPECT_LT((e.blocks[i] - truth).norm(), 0.01 * truth.norm()) << i;
  }
}

TEST(MarkovIdentificationTest, NoisyRecordsConvergeWithMoreTrials) {
  const int n = 40;
  const Eigen::MatrixXd g =
      DenseLiftedModel(IdentificationModel(), n, {1, 1}).matrix();
  double previous = 1e300;
  for (int trials : {3, 12, 48}) {
    const Records r = Record(g, trials, 0.01, 7);
    const MarkovEstimate e =
        EstimateMarkovBlocks(r.inputs, r.outputs, 2, 2, n, 1e-6);
    const Eigen::MatrixXd identified = ToeplitzFromBlocks(e.blocks, n);
    const double error = (identified - g).norm() / g.norm();
    EXPECT_LT(error, previous) << trials;
    previous = error;
  }
  EXPECT_LT(previous, 0.01);  // 47 difference trials: within 1%
}

TEST(MarkovIdentificationTest, BadRecordsAreRefusedNamingWhy) {
  const std::vector<Eigen::VectorXd> one = {Eigen::VectorXd::Zero(4)};
  EXPECT_THROW(EstimateMarkovBlocks(one, one, 2, 2, 2, 0.0),
               std::invalid_argument);
  const std::vector<Eigen::VectorXd> two = {Eigen::VectorXd::Zero(4),
                                            Eigen::VectorXd::Zero(4)};
  EXPECT_THROW(EstimateMarkovBlocks(two, two, 2, 2, 3, 0.0),
               std::invalid_argument);
  EXPECT_THROW(EstimateMarkovBlocks(two, two, 2, 2, 2, -1.0),
               std::invalid_argument);
}

// The rank counts the directions the records excite: one difference trial
// of N samples gives N equations for the 2N unknowns per output, so at most
// N; three give all 2N. A relative ridge is the absolute one scaled by the
// mean diagonal of Phi^T Phi, so both give the same estimate.
TEST(MarkovIdentificationTest, RankConditionAndRelativeRidgeSayWhatWasExcited) {
  const int n = 40;
  const Eigen::MatrixXd g =
      DenseLiftedModel(IdentificationModel(), n, {1, 1}).matrix();
  const Records two = Record(g, 2, 0.0, 3);
  const MarkovEstimate under =
      EstimateMarkovBlocks(two.inputs, two.outputs, 2, 2, n, 1e-9);
  EXPECT_LE(under.numerical_rank, n);
  EXPECT_GT(under.numerical_rank, n / 2);
  EXPECT_GT(under.condition_number, 1e6);
  const Records four = Record(g, 4, 0.0, 3);
  const MarkovEstimate full =
      EstimateMarkovBlocks(four.inputs, four.outputs, 2, 2, n, 0.0);
  EXPECT_EQ(full.numerical_rank, 2 * n);
  EXPECT_TRUE(std::isfinite(full.condition_number));
  ASSERT_EQ(full.relative_residual_per_output.size(), 2u);
  const MarkovEstimate relative = EstimateMarkovBlocksRelativeRidge(
      four.inputs, four.outputs, 2, 2, n, 1e-3);
  const MarkovEstimate absolute = EstimateMarkovBlocks(
      four.inputs, four.outputs, 2, 2, n, 1e-3 * full.normal_mean_diagonal);
  EXPECT_DOUBLE_EQ(relative.ridge, absolute.ridge);
  for (int i = 0; i < n; ++i) {
    EXPECT_LT((relative.blocks[i] - absolute.blocks[i]).norm(),
              1e-12 * (1 + absolute.blocks[i].norm()))
        << i;
  }
}

}  // namespace
}  // namespace hbird
