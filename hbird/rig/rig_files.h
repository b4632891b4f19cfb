// The files hbird exchanges with a real stand, one row per ILC sample.
//
// A rig log (what the rig recorded in one trial; `hbird learn` reads it,
// `hbird replay` writes its simulated twin in the same format):
//
//   t_s,roll_rad,pitch_rad,yaw_rad,tau_roll_nm,tau_pitch_nm,tau_yaw_nm
//
// t_s = n * sample_period_s for n = 0, 1, ... (to within 1 us); angles are
// the measured ZYX Euler angles (`_deg` columns are accepted too); tau_* is
// the ILC torque the rig applied, about body x, y, z. Extra columns are
// ignored, so a rig may log more, but never a second column for a quantity
// hbird reads (roll_rad beside roll_deg, Roll_rad beside roll_rad, roll in
// another unit such as roll_mrad): which one is meant would be a guess.
// The file must end with a complete row and a newline: a log cut short in
// the middle of a number would otherwise still parse.
//
// An input file (what hbird hands the rig to play; `hbird replay` flies
// one):
//
//   t_s,tau_roll_nm,tau_pitch_nm,tau_yaw_nm,w1_rad2ps2,...,w4_rad2ps2,
//   omega1_radps,...,omega4_radps
//
// The torque is held over each sample (zero-order hold); w_i = Omega_i^2 are
// the rotor commands the plant's mixer gives for that torque at the
// collective thrust, and Omega_i their square roots (rad/s), clipped at zero.
#ifndef HBIRD_RIG_RIG_FILES_H_
#define HBIRD_RIG_RIG_FILES_H_

#include <Eigen/Dense>
#include <string>

namespace hbird {

struct RigLog {
  Eigen::MatrixXd angles_rad;  // rows x 3: roll, pitch, yaw
  Eigen::MatrixXd torque_nm;   // rows x 3: applied ILC torque
  std::string sha256;          // of the file's bytes
};

// Reads the first `rows` samples of a rig log at `sample_period_s`. Throws
// CsvError (one line: file, line or column, what was expected) if a column
// is missing or ambiguous, a time is off the grid, the log is shorter than
// `rows`, or its last line has no newline.
RigLog ReadRigLog(const std::string& path, double sample_period_s, int rows);
RigLog ParseRigLog(const std::string& text, const std::string& source,
                   double sample_period_s, int rows);

// The torque of an input file (rows x 3), checked like ReadRigLog.
Eigen::MatrixXd ReadRigInput(const std::string& path, double sample_period_s,
                             int rows);
Eigen::MatrixXd ParseRigInput(const std::string& text,
                              const std::string& source, double sample_period_s,
                              int rows);

// File texts; numbers in their shortest exact form, so reading back gives
// the same doubles (times to 9 significant digits, as a rig writes them).
std::string FormatRigLog(double sample_period_s,
                         const Eigen::MatrixXd& angles_rad,
                         const Eigen::MatrixXd& torque_nm);
std::string FormatRigInput(double sample_period_s,
                           const Eigen::MatrixXd& torque_nm,
                           const Eigen::MatrixXd& rotor_controls_rad2ps2);

}  // namespace hbird

#endif  // HBIRD_RIG_RIG_FILES_H_
