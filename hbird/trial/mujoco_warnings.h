// MuJoCo's own instability warnings during a trial. MuJoCo does not stop
// on a bad number: mj_step warns (mjWARN_BADQPOS, BADQVEL, BADQACC,
// BADCTRL, ...), resets the state to the model's initial one and goes on,
// so a trial that only watched for non-finite states would score a reset
// stand as a smooth flight. Any such warning makes the trial diverged.
#ifndef HBIRD_TRIAL_MUJOCO_WARNINGS_H_
#define HBIRD_TRIAL_MUJOCO_WARNINGS_H_

#include <mujoco/mujoco.h>

#include <optional>
#include <string>

namespace hbird {

struct MujocoWarning {
  std::string name;     // "mjWARN_BADQVEL"; "state reset" if only the reset
  std::string meaning;  // "bad value in qvel", as a clause
  int info = 0;         // MuJoCo's lastinfo (the dof, actuator, count...)
};

// Clears MuJoCo's warning counters: a trial starts with none.
void ClearMujocoWarnings(mjData* data);

// The warning MuJoCo raised during the step that began at `time_before_s`
// (counters cleared before the trial and never since, so any count is this
// trial's), or nothing. A state reset (the simulation time gone back) is one
// too, whatever the counters say. The visual-geometry warning, which only
// rendering raises, is ignored.
std::optional<MujocoWarning> RaisedMujocoWarning(const mjData* data,
                                                 double time_before_s);

}  // namespace hbird

#endif  // HBIRD_TRIAL_MUJOCO_WARNINGS_H_
