// The one gnuplot runner and quoting rule, and the PNG completeness check
// that keeps cut-off pictures out of place.
#include "hbird/plots/gnuplot.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "hbird/plots/png_check.h"
#include "tests/support/file_text.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

namespace fs = std::filesystem;

class GnuplotTest : public ::testing::Test {
 protected:
  void SetUp() override { root_ = temp_.path(); }

  // A small complete PNG drawn by gnuplot, with `title` as its title.
  std::string Draw(const std::string& title, const fs::path& destination) {
    const PlotWorkspace workspace(root_.string());
    workspace.Write("p.gp",
                    "set terminal pngcairo size 200,120 enhanced\n"
                    "set output 'p.png'\nset title " +
                        GnuplotText(title, true) + "\nplot x title " +
                        GnuplotText(title, false) + "\n");
    workspace.RunGnuplot("p.gp");
    workspace.InstallPng("p.png", destination.string());
    return workspace.path();
  }

  ::hbird::testing::TemporaryDirectory temp_{"hbird_gnuplot_"};
  fs::path root_;
};

TEST(GnuplotTextTest, IsOneSingleQuotedLiteralWhateverTheText) {
  const std::string text = "a'b\"c\\d\ne\rf\tg`h`$(i)@j\x7f";
  const std::string literal = GnuplotText(text, false);
  EXPECT_EQ(literal, "'a''b\"c\\d e f g`h`$(i)@j '");
  for (char c : literal) {
    EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 || c == 0x7f);
  }
  // Enhanced text: markup characters print as themselves.
  EXPECT_EQ(GnuplotText("x_1^2 {a} @b &c ~d \\e", true),
            "'x\\_1\\^2 \\{a\\} \\@b \\&c \\~d \\\\e'");
}

TEST_F(GnuplotTest, HostileTitlesRunNothingAndThePictureIsComplete) {
  const fs::path canary = root_ / "CANARY";
  const std::string hostile = "t' `touch " + canary.string() + "` $(touch " +
                              canary.string() + ")\nsystem 'touch " +
                              canary.string() + "'\n! touch " +
                              canary.string() + "\n#";
  const std::string workspace = Draw(hostile, root_ / "out.png");
  EXPECT_FALSE(fs::exists(canary));
  EXPECT_EQ(PngDefect((root_ / "out.png").string()), "");
  EXPECT_FALSE(fs::exists(workspace));  // removed with its files
}

TEST_F(GnuplotTest, AScriptErrorIsAPlotErrorWithGnuplotsLine) {
  const PlotWorkspace workspace(root_.string());
  workspace.Write("p.gp",
                  "set terminal pngcairo\nset output 'p.png'\n"
                  "plot nosuchfunction(x)\n");
  try {
    workspace.RunGnuplot("p.gp");
    FAIL() << "expected PlotError";
  } catch (const PlotError& error) {
    EXPECT_THAT(std::string(error.what()), HasSubstr("nosuchfunction"))
        << error.what();
  }
}

TEST_F(GnuplotTest, ATruncatedPictureIsNeverPutInPlace) {
  Draw("complete", root_ / "good.png");
  const std::string png = testing::FileText(root_ / "good.png");
  ASSERT_GT(png.size(), 100u);
  // Cut at every kind of place: inside the signature, inside a chunk,
  // just before IEND, and trailing bytes after it.
  const std::size_t iend = png.size() - 12;
  for (const std::string& bad :
       {png.substr(0, 5), png.substr(0, png.size() / 2), png.substr(0, iend),
        png.substr(0, png.size() - 1), png + "x", std::string("not a png")}) {
    std::ofstream(root_ / "bad.png", std::ios::binary) << bad;
    EXPECT_NE(PngDefect((root_ / "bad.png").string()), "") << bad.size();
  }
  EXPECT_EQ(PngDefect((root_ / "good.png").string()), "");

  // A picture gnuplot cannot complete (its output is a directory): the
  // destination keeps its old picture.
  std::ofstream(root_ / "dest.png", std::ios::binary) << png;
  const PlotWorkspace workspace(root_.string());
  fs::create_directory(fs::path(workspace.path()) / "p.png");
  workspace.Write("p.gp",
                  "set terminal pngcairo\nset output 'p.png'\n"
                  "plot x\n");
  EXPECT_THROW(
      {
        workspace.RunGnuplot("p.gp");
        workspace.InstallPng("p.png", (root_ / "dest.png").string());
      },
      PlotError);
  EXPECT_EQ(testing::FileText(root_ / "dest.png"), png);

  // And one cut off after gnuplot wrote it.
  const PlotWorkspace second(root_.string());
  std::ofstream(fs::path(second.path()) / "cut.png", std::ios::binary)
      << png.substr(0, iend);
  EXPECT_THROW(second.InstallPng("cut.png", (root_ / "dest.png").string()),
               PlotError);
  EXPECT_EQ(testing::FileText(root_ / "dest.png"), png);
}

}  // namespace
}  // namespace hbird
