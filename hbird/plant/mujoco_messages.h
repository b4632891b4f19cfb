// MuJoCo reports errors and warnings through two process-wide hooks. Left
// unset, an error prints, waits for Enter and exits the process (a whole
// sweep for one case's failure) and a warning is appended to MUJOCO_LOG.TXT
// in the current directory, following any link planted there. hbird sets
// them once, at a command boundary (hbird's main, the Python module's
// import), and nowhere else.
#ifndef HBIRD_PLANT_MUJOCO_MESSAGES_H_
#define HBIRD_PLANT_MUJOCO_MESSAGES_H_

#include <string>

#include "hbird/base/error_kinds.h"

namespace hbird {

// A MuJoCo error (mju_error) on this thread, thrown out of the MuJoCo call
// that raised it: what() is "MuJoCo: <MuJoCo's message>". The mjData it
// happened in may be mid-step; the caller that catches it discards it
// (a sweep case fails alone, with this message).
class MujocoError : public RunError {
 public:
  using RunError::RunError;
};

// Errors become MujocoError; warnings one line "hbird: warning: MuJoCo:
// <message>" on stderr and no file (a warning during a trial also ends it
// as diverged: trial/mujoco_warnings.h). MuJoCo's model compiler installs
// its own thread-local handlers while it compiles, so compile errors still
// arrive as mj_loadXML's error text (plant.h ModelError).
void InstallMujocoMessageHandlers();

// "2.2.2": the MuJoCo library this process runs with.
std::string MujocoVersion();

}  // namespace hbird

#endif  // HBIRD_PLANT_MUJOCO_MESSAGES_H_
