// Consent for code (docs/trust.md): a law plugin that a file names
// (plugins:, --set plugins=..., a sweep grid over plugins, a run directory's
// scenario.yaml) is opened only with --allow-plugins or when the library was
// given by --plugin. The fixture plugin's constructor appends to a marker
// file, so each test sees whether the library was opened at all: without
// consent the marker must not exist, with consent it must.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/support/file_text.h"
#include "tests/support/hbird_process.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

namespace fs = std::filesystem;

using testing::FileText;
using testing::ProcessResult;
using testing::RunHbirdShell;

class PluginConsentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(root() / "lib");
    fs::copy_file(HBIRD_TEST_MARKER_PLUGIN, library());
    ASSERT_EQ(setenv("HBIRD_TEST_PLUGIN_MARKER", marker().c_str(), 1), 0);
  }
  void TearDown() override { unsetenv("HBIRD_TEST_PLUGIN_MARKER"); }

  const fs::path& root() const { return dir_.path(); }
  fs::path library() const { return root() / "lib/marker.so"; }
  fs::path marker() const { return root() / "constructor.marker"; }
  bool Opened() const { return fs::exists(marker()); }

  // A 1 s, 2-trial scenario flying the plugin's law; `extra` is appended.
  std::string Scenario(const std::string& name, const std::string& plugins,
                       const std::string& extra = "",
                       const std::string& law = "test-marker") const {
    const std::string path = (root() / (name + ".yaml")).string();
    std::ofstream(path) << "plant: {model_file: '" << HBIRD_SOURCE_DIR
                        << "/models/hummingbird_stand.xml'}\n"
                        << "trials: 2\ntiming: {trial_length_s: 1}\n"
                        << "reference: {roll: {type: sine, amplitude_rad: "
                           "0.05, start_s: 0.1, period_s: 0.8}}\n"
                        << "law: {name: " << law << "}\n"
                        << plugins << extra;
    return path;
  }

  // The one line a refusal prints for `file`'s plugins[0] at line:col.
  std::string Refusal(const std::string& where) const {
    return "hbird: error: " + where + ": plugins[0]: " + library().string() +
           ": this file names a law plugin, a library whose code would run; "
           "not opened without your consent (pass --allow-plugins, or load "
           "it yourself with --plugin PATH)\n";
  }

  testing::TemporaryDirectory dir_{"hbird_plugin_consent_"};
};

std::string Arg(const std::string& text) { return "'" + text + "'"; }

// validate, run, learn, replay, sweep and fit all read the scenario the same
// way: refused before the library is opened, one line naming the file, its
// line and column, the library and both ways to allow it.
TEST_F(PluginConsentTest, EveryCommandRefusesAFileNamedPluginBeforeOpening) {
  const std::string scenario = Scenario("named", "plugins: [lib/marker.so]\n");
  const std::string out = (root() / "out").string();
  const std::vector<std::string> commands = {
      "validate " + Arg(scenario),
      "run " + Arg(scenario) + " -q --no-plots --out " + Arg(out),
      "sweep " + Arg(scenario) + " -q --out " + Arg(out),
      "fit " + Arg(scenario) + " --out " + Arg(out),
      "learn " + Arg(scenario) + " --state " +
          Arg((root() / "state.json").string()) + " --out " +
          Arg((root() / "u.csv").string()),
      "replay " + Arg(scenario) + " --input " +
          Arg((root() / "u.csv").string()) + " --out " +
          Arg((root() / "log.csv").string()),
  };
  for (const std::string& command : commands) {
    const ProcessResult result = RunHbirdShell(command);
    EXPECT_EQ(result.exit_code, 1) << command << "\n" << result.output;
    EXPECT_EQ(result.output, Refusal(scenario + ":6:11")) << command;
    EXPECT_FALSE(Opened()) << command << ": the plugin's constructor ran";
    EXPECT_FALSE(fs::exists(out)) << command;
  }
}

// Every entry is checked before any is opened: the first entry (given by
// --plugin, so consented) loads, the second is refused, and the refusal
// comes before anything else the file names is opened.
TEST_F(PluginConsentTest, NoEntryIsOpenedWhenALaterOneIsRefused) {
  fs::copy_file(HBIRD_TEST_LAWS_PLUGIN, root() / "lib/laws.so");
  const std::string scenario =
      Scenario("two", "plugins: [lib/laws.so, lib/marker.so]\n");
  const ProcessResult result = RunHbirdShell(
      "validate --plugin " + Arg((root() / "lib/laws.so").string()) + " " +
      Arg(scenario));
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_THAT(result.output, HasSubstr("plugins[1]: " + library().string() +
                                       ": this file names a law plugin"))
      << result.output;
  EXPECT_FALSE(Opened());
}

TEST_F(PluginConsentTest, AllowPluginsOpensTheLibrary) {
  const std::string scenario =
      Scenario("allowed", "plugins: [lib/marker.so]\n");
  const ProcessResult result =
      RunHbirdShell("validate --allow-plugins " + Arg(scenario));
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(Opened());
}

// --plugin PATH is consent for that library: the file naming it reads.
TEST_F(PluginConsentTest, PluginOnTheCommandLineIsConsentForThatLibrary) {
  const std::string scenario = Scenario("given", "plugins: [lib/marker.so]\n");
  const ProcessResult result = RunHbirdShell(
      "validate --plugin " + Arg(library().string()) + " " + Arg(scenario));
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(Opened());
}

// --set plugins=[...] is refused the same way (a sweep case or a resume
// command carries --set too); the line names the assignment.
TEST_F(PluginConsentTest, SetPluginsNeedsConsentToo) {
  const std::string scenario = Scenario("set", "");
  const std::string assignment = "plugins=[" + library().string() + "]";
  const ProcessResult refused =
      RunHbirdShell("validate " + Arg(scenario) + " --set " + Arg(assignment));
  EXPECT_EQ(refused.exit_code, 1) << refused.output;
  EXPECT_THAT(refused.output, HasSubstr("--set " + assignment))
      << refused.output;
  EXPECT_THAT(refused.output, HasSubstr("not opened without your consent"))
      << refused.output;
  EXPECT_FALSE(Opened());
  const ProcessResult allowed =
      RunHbirdShell("validate --allow-plugins " + Arg(scenario) + " --set " +
                    Arg(assignment));
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
  EXPECT_TRUE(Opened());
}

// A sweep grid whose cases name the plugin: the sweep file itself does not,
// so the base (a built-in law) reads; the case is refused before the
// library opens.
TEST_F(PluginConsentTest, ASweepGridOverPluginsIsRefusedWithoutConsent) {
  const std::string scenario = Scenario(
      "grid", "",
      "sweep:\n  grid:\n    plugins: [['" + library().string() + "']]\n",
      "norm-optimal");
  const std::string out = (root() / "sweep").string();
  const ProcessResult refused =
      RunHbirdShell("sweep " + Arg(scenario) + " -q --out " + Arg(out));
  EXPECT_NE(refused.exit_code, 0) << refused.output;
  EXPECT_THAT(refused.output, HasSubstr("not opened without your consent"))
      << refused.output;
  EXPECT_FALSE(Opened());
  const ProcessResult allowed =
      RunHbirdShell("sweep " + Arg(scenario) + " --allow-plugins -q --out " +
                    Arg(out + "_allowed"));
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
  EXPECT_TRUE(Opened());
}

// A run directory (downloaded, or re-read later) lists its plugins in
// scenario.yaml: `hbird render DIR` refuses them without consent and opens
// them with it.
TEST_F(PluginConsentTest, RenderOfARunDirectoryNeedsConsent) {
  const std::string scenario =
      Scenario("to_render", "plugins: [lib/marker.so]\n");
  const fs::path run = root() / "run";
  const ProcessResult ran = RunHbirdShell("run " + Arg(scenario) +
                                          " --allow-plugins -q "
                                          "--no-plots --out " +
                                          Arg(run.string()));
  ASSERT_EQ(ran.exit_code, 0) << ran.output;
  ASSERT_TRUE(Opened());
  fs::remove(marker());

  const std::string still = (root() / "frame.png").string();
  const ProcessResult refused = RunHbirdShell(
      "render " + Arg(run.string()) + " --still 0.5 --out " + Arg(still));
  EXPECT_EQ(refused.exit_code, 1) << refused.output;
  EXPECT_THAT(refused.output, HasSubstr((run / "scenario.yaml").string()))
      << refused.output;
  EXPECT_THAT(refused.output,
              HasSubstr(library().string() + ": this file names a law plugin"))
      << refused.output;
  EXPECT_FALSE(Opened());
  EXPECT_FALSE(fs::exists(still));

  const ProcessResult allowed =
      RunHbirdShell("render " + Arg(run.string()) +
                    " --allow-plugins --still 0.5 --out " + Arg(still));
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
  EXPECT_TRUE(Opened());
  EXPECT_TRUE(fs::exists(still));
}

}  // namespace
}  // namespace hbird
