// What the `hbird identify` tests share: a short PD-stabilised stand at
// 4 ms (so a 4 ms input delay is input_delay_samples: 1), records of its
// linearised model written as rig logs, and the identified file's error
// against the Markov parameters the records came from.
#ifndef HBIRD_TESTS_CLI_IDENTIFY_SUPPORT_H_
#define HBIRD_TESTS_CLI_IDENTIFY_SUPPORT_H_

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "hbird/ilc/lifted_model.h"
#include "hbird/ilc/markov_identification.h"
#include "hbird/rig/rig_files.h"
#include "hbird/scenario/identified_model_file.h"
#include "tests/support/test_support.h"

namespace hbird::testing {

inline constexpr double kIdentifySamplePeriodS = 0.004;
inline constexpr double kIdentifyTrialLengthS = 0.8;  // N = 200
inline constexpr int kIdentifySamples = 200;

// How records are made: N samples at Ts of white torque of `torque_std_nm`
// per sample and channel.
struct IdentifyRecordSpec {
  double sample_period_s = kIdentifySamplePeriodS;
  int samples = kIdentifySamples;
  double torque_std_nm = 0.01;
};

// The stand of these tests; `extra` is appended (perturbation:,
// controller_model:, law:).
inline std::string IdentifyStandYaml(const std::string& extra) {
  return "name: identify_stand\nseed: 0\ntrials: 10\nplant: {model_file: " +
         ShippedModelPath() +
         "}\n"
         "timing: {sample_period_s: 0.004, trial_length_s: 0.8}\n"
         "reference:\n"
         "  roll: {type: minimum_jerk, from_rad: 0, to_rad: 0.05, start_s: "
         "0.1, duration_s: 0.5}\n"
         "  pitch: {type: minimum_jerk, from_rad: 0, to_rad: -0.05, "
         "start_s: 0.1, duration_s: 0.5}\n"
         "feedback: {enabled: true, kp_nm_per_rad: [0.2, 0.2, 0.2], "
         "kd_nms_per_rad: [0.065, 0.065, 0.085]}\n" +
         extra;
}

inline void WriteIdentifyText(const std::filesystem::path& path,
                              const std::string& text) {
  std::ofstream(path) << text;
}

// The realistic stand (stand.preset realistic: CoM above the pivot,
// damping, friction, IMU noise and bias) at the paper's 10 ms, N = 100.
inline std::string IdentifyRealisticStandYaml() {
  return "name: identify_realistic\nseed: 0\nstand: {preset: realistic}\n"
         "plant: {model_file: " +
         ShippedModelPath() +
         "}\n"
         "timing: {sample_period_s: 0.01, trial_length_s: 1.0}\n"
         "feedback: {enabled: true, kp_nm_per_rad: [0.2, 0.2, 0.2], "
         "kd_nms_per_rad: [0.065, 0.065, 0.085]}\n"
         "controller_model: {source: linearised}\nlaw: {name: "
         "norm-optimal}\n";
}

// K trials of white torque through the lifted G (y = G u + d, d a free
// response the same every trial), the outputs measured with white noise of
// `noise_std_rad` and a constant bias; written as rig logs dir/log_k.csv.
inline std::vector<std::string> WriteLinearRecords(
    const std::filesystem::path& dir, const Eigen::MatrixXd& g,
    const std::vector<int>& degrees, int trials, double noise_std_rad,
    unsigned seed, const IdentifyRecordSpec& spec = {}) {
  const int n = spec.samples;
  const int rows = n + 1;
  std::mt19937 random(seed);
  std::normal_distribution<double> normal;
  Eigen::VectorXd free(3 * n);
  for (int i = 0; i < 3 * n; ++i) free[i] = 0.01 * std::sin(0.05 * i);
  std::vector<std::string> files;
  for (int k = 1; k <= trials; ++k) {
    Eigen::VectorXd u(3 * n);
    for (int i = 0; i < 3 * n; ++i) u[i] = spec.torque_std_nm * normal(random);
    const Eigen::VectorXd y = g * u + free;
    Eigen::MatrixXd torque = Eigen::MatrixXd::Zero(rows, 3);
    Eigen::MatrixXd angles = Eigen::MatrixXd::Zero(rows, 3);
    for (int s = 0; s < n; ++s) {
      for (int c = 0; c < 3; ++c) {
        torque(s, c) = u[3 * s + c];
        angles(s + degrees[c], c) = y[3 * s + c];
      }
    }
    for (int s = 0; s < rows; ++s) {
      for (int c = 0; c < 3; ++c) {
        angles(s, c) += 3.5e-3 + noise_std_rad * normal(random);
      }
    }
    const std::string path = (dir / ("log_" + std::to_string(k) + ".csv"));
    WriteIdentifyText(path, FormatRigLog(spec.sample_period_s, angles, torque));
    files.push_back(path);
  }
  return files;
}

// sqrt(sum_i ||g_i - t_i||_F^2) / sqrt(sum_i ||t_i||_F^2) over the N blocks
// of the lifted truth (blocks the file leaves out are zero).
inline double MarkovBlocksError(const IdentifiedModel& model,
                                const Eigen::MatrixXd& truth) {
  const Eigen::MatrixXd identified =
      ToeplitzFromBlocks(model.blocks, model.num_samples);
  // The first block column holds every block once.
  return (identified.leftCols(3) - truth.leftCols(3)).norm() /
         truth.leftCols(3).norm();
}

}  // namespace hbird::testing

#endif  // HBIRD_TESTS_CLI_IDENTIFY_SUPPORT_H_
