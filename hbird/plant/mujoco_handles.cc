#include "hbird/plant/mujoco_handles.h"

#include <stdexcept>

#include "hbird/base/error_kinds.h"

namespace hbird {

UniqueMjModel CopyModel(const mjModel* source) {
  UniqueMjModel copy(mj_copyModel(nullptr, source));
  if (!copy) throw RunError("mj_copyModel failed (out of memory?)");
  return copy;
}

UniqueMjData MakeData(const mjModel* model) {
  UniqueMjData data(mj_makeData(model));
  if (!data) throw RunError("mj_makeData failed (out of memory?)");
  return data;
}

}  // namespace hbird
