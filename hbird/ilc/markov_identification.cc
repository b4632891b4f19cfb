#include "hbird/ilc/markov_identification.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace hbird {

namespace {

MarkovEstimate Estimate(const std::vector<Eigen::VectorXd>& inputs,
                        const std::vector<Eigen::VectorXd>& outputs, int m,
                        int p, int num_blocks, double ridge, bool relative) {
  if (inputs.size() != outputs.size() || inputs.size() < 2) {
    throw std::invalid_argument(
        "identification: expected at least two trials of inputs and outputs");
  }
  if (m < 1 || p < 1 || inputs[0].size() % m != 0) {
    throw std::invalid_argument("identification: bad channel counts");
  }
  const int n = static_cast<int>(inputs[0].size() / m);
  if (num_blocks < 1 || num_blocks > n) {
    throw std::invalid_argument("identification: expected 1 <= blocks <= N = " +
                                std::to_string(n));
  }
  if (!(ridge >= 0)) {
    throw std::invalid_argument("identification: expected ridge >= 0");
  }
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    if (inputs[k].size() != n * m || outputs[k].size() != n * p) {
      throw std::invalid_argument("identification: trial " +
                                  std::to_string(k + 1) +
                                  " has another length than trial 1");
    }
  }
  const int trials = static_cast<int>(inputs.size()) - 1;
  const int rows = trials * n;
  const int unknowns = num_blocks * m;
  // Phi: row (k, t) holds du_k(t), du_k(t-1), ..., du_k(t-M+1).
  Eigen::MatrixXd phi = Eigen::MatrixXd::Zero(rows, unknowns);
  Eigen::MatrixXd dy(rows, p);
  for (int k = 0; k < trials; ++k) {
    const Eigen::VectorXd du = inputs[k + 1] - inputs[0];
    const Eigen::VectorXd dyk = outputs[k + 1] - outputs[0];
    for (int t = 0; t < n; ++t) {
      const int row = k * n + t;
      for (int i = 0; i < num_blocks && i <= t; ++i) {
        phi.block(row, i * m, 1, m) = du.segment((t - i) * m, m).transpose();
      }
      dy.row(row) = dyk.segment(t * p, p).transpose();
    }
  }
  Eigen::MatrixXd normal = phi.transpose() * phi;
  MarkovEstimate out;
  out.normal_mean_diagonal = normal.diagonal().mean();
  const Eigen::VectorXd eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(normal,
                                                     Eigen::EigenvaluesOnly)
          .eigenvalues();  // ascending
  const double top = eigenvalues[eigenvalues.size() - 1];
  const double bottom = eigenvalues[0];
  out.condition_number = bottom > 0 && top > 0
                             ? std::sqrt(top / bottom)
                             : std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < eigenvalues.size(); ++i) {
    if (top > 0 && eigenvalues[i] > kRankTolerance * kRankTolerance * top) {
      ++out.numerical_rank;
    }
  }
  if (relative) ridge *= out.normal_mean_diagonal;
  normal.diagonal().array() += ridge;
  const Eigen::MatrixXd theta =
      normal.ldlt().solve(phi.transpose() * dy);  // unknowns x p
  out.ridge = ridge;
  out.equations = rows;
  out.unknowns = unknowns;
  const Eigen::MatrixXd residual = dy - phi * theta;
  const double scale = dy.norm();
  out.relative_residual = scale > 0 ? residual.norm() / scale : 0.0;
  for (int j = 0; j < p; ++j) {
    const double channel = dy.col(j).norm();
    out.relative_residual_per_output.push_back(
        channel > 0 ? residual.col(j).norm() / channel : 0.0);
  }
  for (int i = 0; i < num_blocks; ++i) {
    out.blocks.push_back(theta.block(i * m, 0, m, p).transpose());
  }
  return out;
}

}  // namespace

MarkovEstimate EstimateMarkovBlocks(const std::vector<Eigen::VectorXd>& inputs,
                                    const std::vector<Eigen::VectorXd>& outputs,
                                    int m, int p, int num_blocks,
                                    double ridge) {
  return Estimate(inputs, outputs, m, p, num_blocks, ridge, false);
}

MarkovEstimate EstimateMarkovBlocksRelativeRidge(
    const std::vector<Eigen::VectorXd>& inputs,
    const std::vector<Eigen::VectorXd>& outputs, int m, int p, int num_blocks,
    double relative_ridge) {
  return Estimate(inputs, outputs, m, p, num_blocks, relative_ridge, true);
}

Eigen::MatrixXd ToeplitzFromBlocks(const std::vector<Eigen::MatrixXd>& blocks,
                                   int num_samples) {
  if (blocks.empty()) throw std::invalid_argument("no Markov blocks");
  const int p = static_cast<int>(blocks[0].rows());
  const int m = static_cast<int>(blocks[0].cols());
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(num_samples * p, num_samples * m);
  for (int row = 0; row < num_samples; ++row) {
    for (int i = 0; i <= row && i < static_cast<int>(blocks.size()); ++i) {
      g.block(row * p, (row - i) * m, p, m) = blocks[i];
    }
  }
  return g;
}

}  // namespace hbird
