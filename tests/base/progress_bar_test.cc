// The progress bar: redrawn in place on a terminal, a line per step or
// nothing elsewhere, and the counts and percentage it shows.
#include "hbird/base/progress_bar.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <sstream>

namespace hbird {
namespace {

using ::testing::HasSubstr;

int Count(const std::string& text, char c) {
  return static_cast<int>(std::count(text.begin(), text.end(), c));
}

TEST(ProgressBarTest, OffATerminalASilentBarWritesNothing) {
  std::ostringstream err;
  ProgressBar bar(err, 5, "frames", /*terminal=*/false,
                  ProgressBar::OffTerminal::kSilent);
  for (int i = 0; i < 5; ++i) bar.Advance();
  EXPECT_EQ(err.str(), "");
  EXPECT_EQ(bar.done(), 5);
}

TEST(ProgressBarTest, OffATerminalALineBarWritesALinePerStep) {
  std::ostringstream err;
  ProgressBar bar(err, 4, "cases", /*terminal=*/false,
                  ProgressBar::OffTerminal::kLinePerStep);
  for (int i = 0; i < 3; ++i) bar.Advance();
  bar.Advance(1, "case 7 failed");
  const std::string text = err.str();
  EXPECT_EQ(Count(text, '\n'), 4);
  EXPECT_EQ(Count(text, '\r'), 0);
  // Plain lines: no bar drawn into a log.
  EXPECT_EQ(Count(text, '#'), 0) << text;
  EXPECT_EQ(Count(text, '['), 0) << text;
  EXPECT_EQ(text.rfind("1/4 cases (25%), elapsed ", 0), 0u) << text;
  EXPECT_THAT(text, HasSubstr("\n2/4 cases (50%), elapsed ")) << text;
  EXPECT_THAT(text, HasSubstr("\n4/4 cases (100%), elapsed ")) << text;
  EXPECT_THAT(text, HasSubstr("(case 7 failed)\n")) << text;
}

TEST(ProgressBarTest, OnlyTheProcessStreamsCanBeTerminals) {
  std::ostringstream text;
  EXPECT_FALSE(IsTerminal(text));
  EXPECT_EQ(IsTerminal(std::cerr), StderrIsTerminal());
}

TEST(ProgressBarTest, OnATerminalOneLineIsRedrawnAndEndedOnce) {
  std::ostringstream err;
  constexpr int kTotal = 1000;
  ProgressBar bar(err, kTotal, "frames", /*terminal=*/true,
                  ProgressBar::OffTerminal::kSilent);
  for (int i = 0; i < kTotal; ++i) bar.Advance();
  const std::string text = err.str();
  EXPECT_EQ(Count(text, '\n'), 1);  // only after the last step
  EXPECT_EQ(text.back(), '\n');
  // Fast steps are not each drawn (at most every 100 ms), but the first
  // and the last are.
  EXPECT_GE(Count(text, '\r'), 2);
  EXPECT_LT(Count(text, '\r'), kTotal / 10);
  EXPECT_THAT(text, HasSubstr("1/1000 frames")) << text;
  EXPECT_THAT(
      text, HasSubstr("[" + std::string(30, '#') + "] 1000/1000 frames  100%"));
  EXPECT_THAT(text, HasSubstr("ETA 0m00s\n")) << text;
}

TEST(ProgressBarTest, QuietDrawsNothingEvenOnATerminal) {
  std::ostringstream err;
  ProgressBar bar(err, 3, "frames", /*terminal=*/true,
                  ProgressBar::OffTerminal::kLinePerStep, /*quiet=*/true);
  for (int i = 0; i < 3; ++i) bar.Advance();
  EXPECT_EQ(err.str(), "");
}

TEST(FormatDurationTest, MinutesSecondsHoursAndUnknown) {
  EXPECT_EQ(FormatDuration(65.4), "1m05s");
  EXPECT_EQ(FormatDuration(7380), "2h03m");
  EXPECT_EQ(FormatDuration(-1), "--");
  EXPECT_EQ(FormatDuration(1.0 / 0.0), "--");
}

}  // namespace
}  // namespace hbird
