// The MJCF loader (mjcf_loader.h): every file a model names is read by the
// bounded reader and given to MuJoCo in a VFS. A model with an include, a
// mesh, a 2D texture and a six-file cube texture compiles to the same model
// as MuJoCo's own loading from disk; a FIFO, a device, a directory, a
// symlink to a FIFO, or a huge sparse file is refused by name, without
// hanging or reading it.
#include "hbird/plant/mjcf_loader.h"

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <future>
#include <string>

#include "hbird/plant/plant.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;

// MuJoCo's custom texture format: int32 width, height, then RGB bytes.
void WriteCustomTexture(const fs::path& path, int width, int height,
                        unsigned char shade) {
  std::ofstream out(path, std::ios::binary);
  const std::int32_t size[2] = {width, height};
  out.write(reinterpret_cast<const char*>(size), sizeof size);
  for (int i = 0; i < 3 * width * height; ++i) {
    out.put(static_cast<char>(shade + i % 7));
  }
}

class MjcfLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(root() / "meshes");
    fs::create_directories(root() / "textures");
    fs::create_directories(root() / "parts");
    std::ofstream(root() / "meshes/wedge.obj")
        << "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\n"
           "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    WriteCustomTexture(root() / "textures/plate.tex", 4, 2, 10);
    const char* faces[] = {"right", "left", "up", "down", "front", "back"};
    for (int i = 0; i < 6; ++i) {
      WriteCustomTexture(root() / "textures" / (std::string(faces[i]) + ".tex"),
                         2, 2, static_cast<unsigned char>(40 * i));
    }
    std::ofstream(root() / "parts/body.xml")
        << "<mujoco>\n  <worldbody>\n"
           "    <body name='b' pos='0 0 1'>\n"
           "      <freejoint/>\n"
           "      <geom type='mesh' mesh='wedge' material='m'/>\n"
           "    </body>\n  </worldbody>\n</mujoco>\n";
  }

  const fs::path& root() const { return dir_.path(); }

  // A model naming `texture` (a 2D texture file) beside the mesh, the cube
  // and the include.
  std::string Model(const std::string& texture = "plate.tex",
                    const std::string& extra_asset = "") const {
    const fs::path path = root() / "model.xml";
    std::ofstream(path)
        << "<?xml version='1.0'?>\n<!-- a comment with file=\"nothing\" -->\n"
           "<mujoco model='t'>\n"
           "  <compiler meshdir='meshes' texturedir='textures/'/>\n"
           "  <asset>\n"
           "    <mesh name='wedge' file='wedge.obj'/>\n"
           "    <texture name='plate' type='2d' file='"
        << texture
        << "'/>\n"
           "    <texture name='sky' type='skybox' fileright='right.tex' "
           "fileleft='left.tex' fileup='up.tex' filedown='down.tex' "
           "filefront='front.tex' fileback='back.tex'/>\n"
           "    <material name='m' texture='plate'/>\n"
        << extra_asset
        << "  </asset>\n"
           "  <include file='parts/body.xml'/>\n"
           "</mujoco>\n";
    return path.string();
  }

  // The ModelError LoadMjcfModel(path) throws, within 10 s: a load that
  // would block on a FIFO is unblocked by opening the FIFO's other end.
  std::string ErrorOf(const std::string& path,
                      const fs::path& fifo = {}) const {
    auto load = std::async(std::launch::async, [path]() -> std::string {
      try {
        LoadMjcfModel(path);
        return "loaded";
      } catch (const ModelError& error) {
        return error.what();
      }
    });
    if (load.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
      if (!fifo.empty()) {
        const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
        if (fd >= 0) ::close(fd);
      }
      load.wait();
      return "blocked";
    }
    return load.get();
  }

  testing::TemporaryDirectory dir_{"hbird_mjcf_"};
};

// The independent computation: MuJoCo reading the same files from disk.
TEST_F(MjcfLoaderTest, CompilesTheSameModelAsMujocoFromDisk) {
  const std::string path = Model();
  const UniqueMjModel ours = LoadMjcfModel(path);
  char error[1000] = "";
  const UniqueMjModel theirs(
      mj_loadXML(path.c_str(), nullptr, error, sizeof error));
  ASSERT_TRUE(theirs) << error;
  ASSERT_TRUE(ours);
  EXPECT_EQ(ours->nbody, 2);
  EXPECT_EQ(ours->nmesh, 1);
  EXPECT_EQ(ours->ntex, 2);
  EXPECT_EQ(ours->nmeshvert, theirs->nmeshvert);
  EXPECT_EQ(ours->ntexdata, theirs->ntexdata);
  for (int i = 0; i < 3 * ours->nmeshvert; ++i) {
    EXPECT_EQ(ours->mesh_vert[i], theirs->mesh_vert[i]) << i;
  }
  for (int i = 0; i < ours->ntexdata; ++i) {
    ASSERT_EQ(ours->tex_rgb[i], theirs->tex_rgb[i]) << i;
  }
  // The skybox's six faces are the six files, in MuJoCo's order.
  EXPECT_EQ(ours->tex_height[1], 6 * 2);
}

TEST_F(MjcfLoaderTest, ListsEveryFileTheModelNames) {
  const std::string path = Model();
  std::vector<std::string> files;
  for (const MjcfFileReference& file : MjcfFiles(path)) {
    files.push_back(fs::path(file.path).lexically_normal().string());
  }
  const std::string r = root().string();
  EXPECT_EQ(files, (std::vector<std::string>{
                       r + "/model.xml", r + "/parts/body.xml",
                       r + "/meshes/wedge.obj", r + "/textures/plate.tex",
                       r + "/textures/right.tex", r + "/textures/left.tex",
                       r + "/textures/up.tex", r + "/textures/down.tex",
                       r + "/textures/front.tex", r + "/textures/back.tex"}));
}

TEST_F(MjcfLoaderTest, AFifoTextureIsRefusedWithoutBlocking) {
  const fs::path fifo = root() / "textures/fifo.tex";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string message = ErrorOf(Model("fifo.tex"), fifo);
  EXPECT_EQ(message, root().string() +
                         "/model.xml:7: <texture file>: " + fifo.string() +
                         ": cannot read model file: expected a regular file, "
                         "got a FIFO");
}

TEST_F(MjcfLoaderTest, ASymlinkToAFifoIsRefusedToo) {
  const fs::path fifo = root() / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_symlink(fifo, root() / "textures/link.tex");
  const std::string message = ErrorOf(Model("link.tex"), fifo);
  EXPECT_THAT(message, HasSubstr("link.tex: cannot read model file: expected a "
                                 "regular file, got a FIFO"))
      << message;
}

// 2 GB of holes: refused by its size, before a byte is read or allocated.
TEST_F(MjcfLoaderTest, AHugeSparseTextureIsRefusedBySize) {
  const fs::path huge = root() / "textures/huge.tex";
  std::ofstream(huge).close();
  fs::resize_file(huge, std::uintmax_t{2} << 30);
  const std::string message = ErrorOf(Model("huge.tex"));
  EXPECT_EQ(message, root().string() +
                         "/model.xml:7: <texture file>: " + huge.string() +
                         ": model file is 2147483648 bytes, "
                         "expected at most 134217728 (128 MiB)");
}

TEST_F(MjcfLoaderTest, IncludesOfDevicesDirectoriesAndNonXmlAreRefused) {
  const std::string r = root().string();
  const auto with_include = [&](const std::string& file) {
    const fs::path path = root() / "inc.xml";
    std::ofstream(path) << "<mujoco><include file='" << file
                        << "'/></mujoco>\n";
    return path.string();
  };
  // MuJoCo prefixes the model's directory even to an absolute include.
  EXPECT_EQ(ErrorOf(with_include("../../../../../../../../../dev/zero")),
            r + "/inc.xml:1: <include file>: " + r +
                "/../../../../../../../../../dev/zero: cannot read model "
                "file: expected a regular file, got a character device");
  EXPECT_EQ(ErrorOf(with_include("parts")),
            r + "/inc.xml:1: <include file>: " + r +
                "/parts: cannot read model file: expected a regular file, got "
                "a directory");
  // A file like the shadow password file: refused as not XML, and the
  // message says where, never what the file holds.
  std::ofstream(root() / "secrets") << "root:SECRET_MARKER_77:19000:0:99999\n";
  const std::string secret = ErrorOf(with_include("secrets"));
  EXPECT_EQ(secret, r + "/secrets:1: cannot read the MJCF: expected XML tags "
                        "only, got text outside a tag");
  EXPECT_THAT(secret, Not(HasSubstr("SECRET")));
}

TEST_F(MjcfLoaderTest, AnIncludeCycleIsRefused) {
  std::ofstream(root() / "a.xml") << "<mujoco><include file='b.xml'/></mujoco>";
  std::ofstream(root() / "b.xml") << "<mujoco><include file='a.xml'/></mujoco>";
  const std::string message = ErrorOf((root() / "a.xml").string());
  EXPECT_THAT(message, HasSubstr("a.xml is included twice")) << message;
}

// MuJoCo's VFS knows files by name alone: two of one name would be
// confused, so they are refused, as is a file attribute on an element
// that is not known to read one (it would be opened from disk).
TEST_F(MjcfLoaderTest, AmbiguousOrUnknownFileReferencesAreRefused) {
  fs::create_directories(root() / "other");
  WriteCustomTexture(root() / "other/plate.tex", 4, 2, 99);
  const std::string twice = ErrorOf(Model("plate.tex",
                                          "    <texture name='p2' type='2d' "
                                          "file='../other/plate.tex'/>\n"));
  EXPECT_THAT(twice, HasSubstr("have the same file name")) << twice;
  const std::string unknown = ErrorOf(
      Model("plate.tex", "    <numeric name='n' data='1' file='x'/>\n"));
  EXPECT_THAT(unknown,
              HasSubstr("<numeric file>: hbird reads the files of include, "
                        "mesh, skin, hfield and texture only"))
      << unknown;
}

TEST_F(MjcfLoaderTest, DeclarationsAndUnknownEntitiesAreRefused) {
  const fs::path path = root() / "doctype.xml";
  std::ofstream(path) << "<!DOCTYPE x [<!ENTITY e SYSTEM '/etc/passwd'>]>\n"
                         "<mujoco/>\n";
  EXPECT_EQ(ErrorOf(path.string()),
            path.string() +
                ":1: cannot read the MJCF: a declaration "
                "(<!DOCTYPE ...>) is not read");
  std::ofstream(path) << "<mujoco><asset><mesh file='&e;'/></asset></mujoco>\n";
  EXPECT_EQ(ErrorOf(path.string()),
            path.string() +
                ":1: cannot read the MJCF: an unknown entity in "
                "an attribute value");
}

// The shipped stand still loads through Plant::Load (which uses this).
TEST_F(MjcfLoaderTest, TheShippedModelLoads) {
  const UniqueMjModel model =
      LoadMjcfModel(HBIRD_SOURCE_DIR "/models/hummingbird_stand.xml");
  ASSERT_TRUE(model);
  EXPECT_EQ(model->nv, 3);
}

}  // namespace
}  // namespace hbird
