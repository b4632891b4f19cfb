#include "hbird/plant/mujoco_messages.h"

#include <mujoco/mujoco.h>

#include <iostream>
#include <string_view>

namespace hbird {
namespace {

std::string_view WithoutTrailingNewlines(std::string_view message) {
  while (!message.empty() &&
         (message.back() == '\n' || message.back() == '\r')) {
    message.remove_suffix(1);
  }
  return message;
}

// MuJoCo is C; its library carries unwind tables (.eh_frame), so the
// exception passes through its frames to the hbird code that called it.
void ThrowMujocoError(const char* message) {
  throw MujocoError("MuJoCo: " + std::string(WithoutTrailingNewlines(message)));
}

void PrintMujocoWarning(const char* message) {
  std::cerr << "hbird: warning: MuJoCo: " << WithoutTrailingNewlines(message)
            << std::endl;
}

}  // namespace

void InstallMujocoMessageHandlers() {
  mju_user_error = ThrowMujocoError;
  mju_user_warning = PrintMujocoWarning;
}

std::string MujocoVersion() { return mj_versionString(); }

}  // namespace hbird
