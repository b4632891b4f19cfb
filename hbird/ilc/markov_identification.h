// The lifted model identified from trial records (`hbird identify`,
// docs/identify.md): the lifted G of a causal LTI
// plant is block lower-triangular Toeplitz, fixed by its Markov blocks
// g_0..g_(N-1) (p x m, g_i = C A^(i + r_j - 1) B row by row, as
// DenseLiftedModel builds it). From trials k = 1..K with lifted inputs u_k
// and outputs y_k = G u_k + d (d: the free response and any repeating
// disturbance, the same every trial) the differences to the first trial,
// y_k - y_1 = G (u_k - u_1), are linear in the blocks; each output channel
// is a ridge least-squares problem
//   min ||Phi theta - dy||^2 + ridge ||theta||^2
// with theta the channel's rows of g_0..g_(M-1). Eigen only.
#ifndef HBIRD_ILC_MARKOV_IDENTIFICATION_H_
#define HBIRD_ILC_MARKOV_IDENTIFICATION_H_

#include <Eigen/Dense>
#include <vector>

namespace hbird {

struct MarkovEstimate {
  std::vector<Eigen::MatrixXd> blocks;  // g_0..g_(M-1), each p x m
  double ridge = 0.0;                   // as given (absolute)
  int equations = 0;                    // rows per channel: (K - 1) N
  int unknowns = 0;                     // per channel: M m
  // ||dy - Phi theta|| / ||dy|| over every channel, and per channel.
  double relative_residual = 0.0;
  std::vector<double> relative_residual_per_output;
  // Of Phi (the same for every channel), from the eigenvalues of Phi^T Phi
  // before the ridge: the mean of its diagonal (the scale a relative ridge
  // multiplies), sigma_max / sigma_min (infinite when singular) and the
  // singular values above kRankTolerance sigma_max (directions the records
  // excite; the ridge pulls the others to zero).
  double normal_mean_diagonal = 0.0;
  double condition_number = 0.0;
  int numerical_rank = 0;
};

// sigma_i > kRankTolerance sigma_max counts towards the rank: about the
// smallest ratio the eigenvalues of Phi^T Phi resolve in double precision.
inline constexpr double kRankTolerance = 1e-6;

// `inputs[k]` (N m) and `outputs[k]` (N p) are trial k's lifted vectors,
// stacked sample by sample. At least two trials, 1 <= num_blocks <= N,
// ridge >= 0. Throws std::invalid_argument naming what is wrong.
MarkovEstimate EstimateMarkovBlocks(const std::vector<Eigen::VectorXd>& inputs,
                                    const std::vector<Eigen::VectorXd>& outputs,
                                    int num_inputs, int num_outputs,
                                    int num_blocks, double ridge);

// The same with the ridge relative to the data: ridge = relative_ridge *
// mean(diag(Phi^T Phi)), so it does not depend on the input's units or the
// record's length (MarkovEstimate::ridge holds the absolute value).
MarkovEstimate EstimateMarkovBlocksRelativeRidge(
    const std::vector<Eigen::VectorXd>& inputs,
    const std::vector<Eigen::VectorXd>& outputs, int num_inputs,
    int num_outputs, int num_blocks, double relative_ridge);

// The (N p) x (N m) lifted matrix of `blocks` (blocks past the last: 0).
Eigen::MatrixXd ToeplitzFromBlocks(const std::vector<Eigen::MatrixXd>& blocks,
                                   int num_samples);

}  // namespace hbird

#endif  // HBIRD_ILC_MARKOV_IDENTIFICATION_H_
