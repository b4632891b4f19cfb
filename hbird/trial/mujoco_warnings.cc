#include "hbird/trial/mujoco_warnings.h"

#include <array>
#include <cstring>

namespace hbird {
namespace {

struct WarningName {
  mjtWarning warning;
  const char* name;
  const char* meaning;
};

// In the order mj_step meets them (position, velocity, control, then
// acceleration), so the first listed is the cause when one step raises
// several; then the arena and inertia warnings. mjWARN_VGEOMFULL is
// rendering's.
constexpr std::array<WarningName, 7> kWarnings = {{
    {mjWARN_BADQPOS, "mjWARN_BADQPOS", "bad value in qpos"},
    {mjWARN_BADQVEL, "mjWARN_BADQVEL", "bad value in qvel"},
    {mjWARN_BADCTRL, "mjWARN_BADCTRL", "bad value in ctrl"},
    {mjWARN_BADQACC, "mjWARN_BADQACC", "bad value in qacc"},
    {mjWARN_INERTIA, "mjWARN_INERTIA", "(near) singular inertia matrix"},
    {mjWARN_CONTACTFULL, "mjWARN_CONTACTFULL", "too many contacts"},
    {mjWARN_CNSTRFULL, "mjWARN_CNSTRFULL", "too many constraints"},
}};

}  // namespace

void ClearMujocoWarnings(mjData* data) {
  std::memset(data->warning, 0, sizeof data->warning);
}

std::optional<MujocoWarning> RaisedMujocoWarning(const mjData* data,
                                                 double time_before_s) {
  for (const WarningName& entry : kWarnings) {
    const mjWarningStat& stat = data->warning[entry.warning];
    if (stat.number > 0) {
      return MujocoWarning{entry.name, entry.meaning, stat.lastinfo};
    }
  }
  // mj_resetData sets the time to 0 (and may clear the counters with it).
  if (data->time < time_before_s) {
    return MujocoWarning{"state reset", "MuJoCo reset the state", 0};
  }
  return std::nullopt;
}

}  // namespace hbird
