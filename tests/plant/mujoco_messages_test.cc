// MuJoCo's errors at the command boundary (mujoco_messages.h): with the
// handlers installed, an error inside a MuJoCo call is a MujocoError thrown
// on the thread that made the call (a sweep case fails alone) instead of
// MuJoCo's print-and-exit; the model compiler's own errors stay load errors.
#include "hbird/plant/mujoco_messages.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <fstream>
#include <string>
#include <thread>

#include "hbird/plant/mjcf_loader.h"
#include "hbird/plant/mujoco_handles.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

const std::string kStandModel =
    std::string(HBIRD_SOURCE_DIR) + "/models/hummingbird_stand.xml";

// More stack than any model has (2^30 mjtNums; MuJoCo 2.2.2 takes an
// int): mj_stackAlloc calls mju_error.
void OverflowTheStack(mjData* data) { mj_stackAlloc(data, 1 << 30); }

TEST(MujocoMessagesTest, AnErrorInsideMujocoIsThrownToTheCaller) {
  InstallMujocoMessageHandlers();
  const UniqueMjModel model = LoadMjcfModel(kStandModel);
  const UniqueMjData data = MakeData(model.get());
  try {
    OverflowTheStack(data.get());
    FAIL() << "expected a MujocoError";
  } catch (const MujocoError& error) {
    EXPECT_THAT(error.what(), HasSubstr("MuJoCo: Stack overflow"));
  }
  // The process goes on: a fresh mjData of the same model steps.
  const UniqueMjData fresh = MakeData(model.get());
  mj_step(model.get(), fresh.get());
  EXPECT_GT(fresh->time, 0.0);
}

TEST(MujocoMessagesTest, EachThreadGetsItsOwnError) {
  InstallMujocoMessageHandlers();
  const UniqueMjModel model = LoadMjcfModel(kStandModel);
  std::array<bool, 2> caught = {false, false};
  std::array<std::thread, 2> threads;
  for (std::size_t i = 0; i < threads.size(); ++i) {
    threads[i] = std::thread([&, i] {
      const UniqueMjData data = MakeData(model.get());
      try {
        OverflowTheStack(data.get());
      } catch (const MujocoError&) {
        caught[i] = true;
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_TRUE(caught[0]);
  EXPECT_TRUE(caught[1]);
}

TEST(MujocoMessagesTest, CompileErrorsStayTheLoadersError) {
  InstallMujocoMessageHandlers();
  testing::TemporaryDirectory directory;
  const std::string path = (directory.path() / "tiny_stack.xml").string();
  std::ofstream(path) << "<mujoco><size nstack=\"5\"/><worldbody><body>"
                         "<freejoint/><geom size=\"0.1\"/></body>"
                         "</worldbody></mujoco>";
  char message[1000] = "";
  mjModel* model = mj_loadXML(path.c_str(), nullptr, message, sizeof message);
  EXPECT_EQ(model, nullptr);
  EXPECT_THAT(std::string(message), HasSubstr("Stack overflow"));
  if (model != nullptr) mj_deleteModel(model);
}

TEST(MujocoMessagesTest, NamesTheLibraryVersion) {
  EXPECT_EQ(MujocoVersion(), std::string(mj_versionString()));
  EXPECT_THAT(MujocoVersion(), HasSubstr("."));
}

}  // namespace
}  // namespace hbird
