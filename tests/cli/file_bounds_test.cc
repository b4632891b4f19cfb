// Files a scenario names, through the `hbird` executable (docs/trust.md):
// model assets that are FIFOs or huge are refused in one line without a
// hang, a reference or fit target CSV that is a system file is never quoted,
// and a YAML file of under 1 KB whose aliases explode is refused at once,
// wherever hbird reads YAML (scenario, --set, sweep, run directory).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/billion_laughs.h"
#include "tests/support/file_text.h"
#include "tests/support/hbird_process.h"
#include "tests/support/run_process.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;

using testing::ProcessResult;

// `hbird ARGUMENTS` under timeout(1): a hang is exit code 124, not a
// test that never ends.
ProcessResult RunBounded(const std::string& arguments) {
  return testing::RunHbirdShell(arguments, "timeout 60 ");
}

std::string Quoted(const std::string& text) { return "'" + text + "'"; }

int Lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

constexpr const char* kSecret = "SECRET_MARKER_5f3a";

class FileBoundsTest : public ::testing::Test {
 protected:
  const fs::path& root() const { return dir_.path(); }

  std::string Write(const std::string& name, const std::string& text) const {
    const fs::path path = root() / name;
    std::ofstream(path) << text;
    return path.string();
  }

  // A short scenario on `model` (the shipped one by default).
  std::string Scenario(const std::string& extra,
                       const std::string& model = HBIRD_SOURCE_DIR
                       "/models/hummingbird_stand.xml") const {
    return Write("scenario.yaml", "plant: {model_file: '" + model +
                                      "'}\ntrials: 2\ntiming: "
                                      "{trial_length_s: 1}\n" +
                                      extra);
  }

  // The shipped model with one more asset, a texture read from `texture`.
  std::string ModelWithTexture(const std::string& texture) const {
    std::string model =
        testing::FileText(HBIRD_SOURCE_DIR "/models/hummingbird_stand.xml");
    const std::size_t asset = model.find("<asset>");
    model.insert(asset + 7, "\n    <texture name='user' type='2d' file='" +
                                texture + "'/>");
    return Write("model.xml", model);
  }

  testing::TemporaryDirectory dir_{"hbird_file_bounds_"};
};

// On main this blocked for ever: MuJoCo opened the FIFO and waited.
TEST_F(FileBoundsTest, AFifoTextureIsOneLineAndNoHang) {
  ASSERT_EQ(::mkfifo((root() / "fifo.png").c_str(), 0600), 0);
  const std::string model = ModelWithTexture("fifo.png");
  const ProcessResult result =
      RunBounded("validate " + Quoted(Scenario("", model)));
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_EQ(Lines(result.output), 1) << result.output;
  EXPECT_THAT(result.output, HasSubstr(model + ":")) << result.output;
  EXPECT_THAT(result.output,
              HasSubstr("<texture file>: " + (root() / "fifo.png").string() +
                        ": cannot read model file: expected a regular "
                        "file, got a FIFO"))
      << result.output;
  // The same model through --set plant.model_file.
  const ProcessResult set =
      RunBounded("validate " + Quoted(Scenario("")) + " --set " +
                 Quoted("plant.model_file=" + model));
  EXPECT_EQ(set.exit_code, 1) << set.output;
  EXPECT_THAT(set.output, HasSubstr("got a FIFO")) << set.output;
}

// On main a 2 GB sparse texture was read whole (2.1 GB resident).
TEST_F(FileBoundsTest, AHugeSparseTextureIsRefusedBySize) {
  std::ofstream(root() / "huge.png").close();
  fs::resize_file(root() / "huge.png", std::uintmax_t{2} << 30);
  const ProcessResult result = RunBounded(
      "validate " + Quoted(Scenario("", ModelWithTexture("huge.png"))));
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_EQ(Lines(result.output), 1) << result.output;
  EXPECT_THAT(result.output,
              HasSubstr("model file is 2147483648 bytes, expected at "
                        "most 134217728 (128 MiB)"))
      << result.output;
}

// A reference CSV naming a file like /etc/shadow or /etc/passwd: the
// message says which file, which line and what was expected, never a line
// of it; every way the parse can stop is tried.
TEST_F(FileBoundsTest, AReferenceCsvIsNeverQuoted) {
  const std::string secret(kSecret);
  for (const std::string& text :
       {"root:" + secret + ":19000:0:99999:7:::\nbin:*:19000:0:99999:7:::\n",
        "t_s,roll_rad\n0," + secret + "\n", "t_s," + secret + "\n0,0\n",
        std::string("t_s,pitch_rad\n0,0\n1,0\n"),
        "t_s,roll_rad," + secret + "_rad\n0,0\n"}) {
    const std::string csv = Write("shadow", text);
    const ProcessResult result = RunBounded(
        "validate " +
        Quoted(Scenario("reference: {roll: {type: csv, file: shadow}}\n")));
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_EQ(Lines(result.output), 1) << result.output;
    EXPECT_THAT(result.output, Not(HasSubstr(kSecret))) << result.output;
    EXPECT_THAT(result.output, HasSubstr(csv)) << result.output;
  }
  // The real one, if this machine has it: no line of it in the message.
  if (fs::exists("/etc/passwd")) {
    const ProcessResult result =
        RunBounded("validate " +
                   Quoted(Scenario(
                       "reference: {roll: {type: csv, file: /etc/passwd}}\n")));
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_THAT(result.output, Not(HasSubstr("root:"))) << result.output;
    EXPECT_THAT(result.output, Not(HasSubstr("/bin/"))) << result.output;
  }
}

TEST_F(FileBoundsTest, AFitTargetCsvIsNeverQuoted) {
  const std::string secret(kSecret);
  for (const std::string& text :
       {"root:" + secret + ":19000:0:99999:7:::\n",
        secret + ",error_2norm_pitch\n1,0.1\n2,0.05\n",
        "trial,error_2norm_pitch\n1," + secret + "\n"}) {
    Write("target", text);
    const ProcessResult result = RunBounded(
        "fit " +
        Quoted(Scenario("law: {name: norm-optimal}\nfit:\n  parameters:\n    "
                        "law.settings.r: {range: [1, 10]}\n"
                        "  target: {csv: target, channel: pitch}\n")) +
        " --out " + Quoted((root() / "fit").string()));
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_EQ(Lines(result.output), 1) << result.output;
    EXPECT_THAT(result.output, Not(HasSubstr(kSecret))) << result.output;
    EXPECT_THAT(result.output, HasSubstr("fit.target.csv")) << result.output;
  }
}

// Nine anchors of nine aliases each, 342 bytes: 9^9 nodes once expanded.
std::string BillionLaughs() { return testing::BillionLaughAnchors(); }

TEST_F(FileBoundsTest, BillionLaughsIsRefusedEverywhereYamlIsRead) {
  const std::string laughs = BillionLaughs();
  ASSERT_LT(laughs.size(), 1024u);
  const std::string scenario =
      Write("laughs.yaml", laughs + "description: *a8\n");
  const ProcessResult validate = RunBounded("validate " + Quoted(scenario));
  EXPECT_EQ(validate.exit_code, 1) << validate.output;
  EXPECT_EQ(validate.output, "hbird: error: " + scenario +
                                 ":7:10: YAML aliases expand to more than "
                                 "1048576 nodes (expected a document that "
                                 "stays small when its aliases are "
                                 "expanded)\n");
  // A sweep file and a fit file are scenario files first.
  for (const char* command : {"sweep", "fit", "run"}) {
    const ProcessResult result =
        RunBounded(std::string(command) + " " + Quoted(scenario) + " --out " +
                   Quoted((root() / "out").string()));
    EXPECT_EQ(result.exit_code, 1) << command << ": " << result.output;
    EXPECT_THAT(result.output,
                HasSubstr(scenario + ":7:10: YAML aliases expand"))
        << command << ": " << result.output;
  }
  // A run directory's scenario.yaml, read by render.
  fs::create_directories(root() / "run");
  Write("run/scenario.yaml", laughs + "description: *a8\n");
  Write("run/summary.json", "{\"trials\": []}");
  const ProcessResult render = RunBounded(
      "render " + Quoted((root() / "run").string()) + " --still 0.1");
  EXPECT_EQ(render.exit_code, 1) << render.output;
  EXPECT_THAT(render.output, HasSubstr((root() / "run/scenario.yaml").string() +
                                       ":7:10: YAML aliases expand"))
      << render.output;
}

}  // namespace
}  // namespace hbird
