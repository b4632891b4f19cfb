// A video frame explains itself (issue 22 part 4), checked on its pixels:
// text stays inside its pane at the default size and at 1280x720, the
// legend shows the ghost's and the arrow's colours, the plots' time cursor
// moves with time, the error plot shows a small error as plainly as a large
// one, and a weak gust's arrow shows beside the body, not under its hub.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "hbird/render/inset_plots.h"
#include "hbird/render/pane_layout.h"
#include "hbird/render/trial_renderer.h"
#include "tests/support/render_test_support.h"

namespace hbird {
namespace {

using Frame = std::vector<std::uint8_t>;

constexpr FrameContent kNothing{false, false, false, false, false, false};

// Pixels (row 0 at the bottom, as mjrRect counts) where two frames differ.
std::vector<bool> FrameDifference(const Frame& a, const Frame& b) {
  std::vector<bool> mask(a.size() / 3);
  for (std::size_t p = 0; p < mask.size(); ++p) {
    int difference = 0;
    for (int c = 0; c < 3; ++c) {
      difference += std::abs(a[3 * p + c] - b[3 * p + c]);
    }
    mask[p] = difference > 24;
  }
  return mask;
}

// Pixels of `rect` within 40 (sum over RGB) of `rgb` (0..1).
int PixelsOfColour(const Frame& frame, int width, const mjrRect& rect,
                   const std::array<float, 3>& rgb) {
  int count = 0;
  for (int y = rect.bottom; y < rect.bottom + rect.height; ++y) {
    for (int x = rect.left; x < rect.left + rect.width; ++x) {
      const std::size_t p = 3 * (static_cast<std::size_t>(y) * width + x);
      int distance = 0;
      for (int c = 0; c < 3; ++c) {
        distance += std::abs(frame[p + c] - static_cast<int>(255 * rgb[c]));
      }
      count += distance < 40;
    }
  }
  return count;
}

// Names longer than any pane is wide: the text must be cut to fit.
const VideoLabels kLongLabels{
    "a_scenario_whose_name_is_much_longer_than_any_pane_is_wide",
    "gradient-optimal (a law with a long name)", 16};

// The default frame (640x480, two panes side by side), shared by the tests:
// a GL context takes most of a second to make. Shadows and reflections
// off: a shadow or mirror image is not the body.
class VideoFrameTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    unsetenv("DISPLAY");
    char error[1000] = "";
    model_ = mj_loadXML(testing::ShippedModelPath().c_str(), nullptr, error,
                        sizeof error);
    ASSERT_NE(model_, nullptr) << error;
    renderer_ = new TrialRenderer(model_, Settings(640, 480), kLongLabels);
  }
  static void TearDownTestSuite() {
    delete renderer_;
    renderer_ = nullptr;
    mj_deleteModel(model_);
    model_ = nullptr;
  }
  static RenderSettings Settings(int width, int height) {
    RenderSettings settings;
    settings.width_px = width;
    settings.height_px = height;
    settings.layout = RenderLayout::kSideBySide;
    settings.shadows = false;
    settings.reflections = false;
    return settings;
  }

  static constexpr int kWidth = 640;
  static inline mjModel* model_ = nullptr;
  static inline TrialRenderer* renderer_ = nullptr;
};

TEST_F(VideoFrameTest, TextStaysInsideEachPaneAtTheDefaultSizeAnd1280x720) {
  const TrialRecord first = testing::SyntheticTrial(1.0, 0.01, 0.05, 0.3, 1);
  const TrialRecord last = testing::SyntheticTrial(1.0, 0.01, 1e-4, 0.3, 16);
  const TrialReplay a(first), b(last);
  const TrialReplay* panes[] = {&a, &b};
  TrialRenderer large(model_, Settings(1280, 720), kLongLabels);
  for (TrialRenderer* renderer : {renderer_, &large}) {
    const int width = renderer->width_px();
    const int height = renderer->height_px();
    FrameContent text = kNothing;
    text.overlay = true;
    Frame bare, drawn;
    renderer->RenderFrame(panes, 0.4, kNothing, &bare);  // a gust acts
    renderer->RenderFrame(panes, 0.4, text, &drawn);
    const std::vector<bool> ink = FrameDifference(bare, drawn);
    for (int pane = 0; pane < 2; ++pane) {
      const int right = width * (pane + 1) / 2;
      // Text (and its box) cut off at the pane's edge would reach its last
      // columns; text that fits ends before them.
      int rightmost = -1;
      for (int y = 0; y < height; ++y) {
        for (int x = right - width / 2; x < right; ++x) {
          if (ink[static_cast<std::size_t>(y) * width + x]) {
            rightmost = std::max(rightmost, x);
          }
        }
      }
      std::cout << width << "x" << height << " pane " << pane
                << ": text ends at column " << rightmost << " of " << right
                << "\n";
      EXPECT_GE(rightmost, right - width / 2 + width / 8) << "no text drawn";
      EXPECT_LT(rightmost, right - 3)
          << width << "x" << height << " pane " << pane;
    }
  }
}

TEST_F(VideoFrameTest, PaneTitlesSayBeforeAndAfterLearningAndFit) {
  const mjrContext& context = renderer_->mujoco_context();
  EXPECT_EQ(PaneTitle(context, 1, 1000), "trial 1 (before learning)");
  EXPECT_EQ(PaneTitle(context, 16, 1000), "trial 16 (after learning)");
  const int narrow = TextWidthPx(context, mjFONT_BIG, "trial 16 (after)") + 2;
  EXPECT_EQ(PaneTitle(context, 16, narrow), "trial 16 (after)");
  EXPECT_LE(TextWidthPx(context, mjFONT_BIG, PaneTitle(context, 160, 60)), 60);
  // Widths are the font's own: a wider string measures wider.
  EXPECT_GT(TextWidthPx(context, mjFONT_NORMAL, "WWWW"),
            TextWidthPx(context, mjFONT_NORMAL, "iiii"));
  EXPECT_GT(TextWidthPx(context, mjFONT_BIG, "trial"),
            TextWidthPx(context, mjFONT_NORMAL, "trial"));
  const std::string cut =
      FitToWidth(context, mjFONT_NORMAL, "\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9xyz",
                 TextWidthPx(context, mjFONT_NORMAL, "MMM..."));
  EXPECT_THAT(cut, ::testing::EndsWith("..."));
  // Never inside a UTF-8 sequence: what is left before "..." is whole é's.
  EXPECT_EQ((cut.size() - 3) % 2, 0u) << cut;
}

TEST_F(VideoFrameTest, LegendShowsTheGhostAndArrowColours) {
  const TrialRecord gusty = testing::SyntheticTrial(1.0, 0.01, 0.05, 0.3);
  TrialRecord calm = gusty;
  calm.disturbance_wrench.setZero();
  FrameContent text = kNothing;
  text.overlay = true;
  const std::array<float, 3> ghost = {1.0f, 0.15f, 0.85f};
  const std::array<float, 3> arrow = {1.0f, 0.55f, 0.05f};
  for (const TrialRecord* record :
       {&gusty, static_cast<const TrialRecord*>(&calm)}) {
    const TrialReplay replay(*record);
    const TrialReplay* panes[] = {&replay, &replay};
    Frame frame;
    renderer_->RenderFrame(panes, 0.1, text, &frame);
    const bool disturbed = record == &gusty;
    const PaneLayout layout = renderer_->LayoutOfPane(0, 2, disturbed);
    const int ghost_pixels =
        PixelsOfColour(frame, kWidth, layout.legend, ghost);
    const int arrow_pixels =
        PixelsOfColour(frame, kWidth, layout.legend, arrow);
    std::cout << (disturbed ? "gust" : "calm") << ": legend ghost "
              << ghost_pixels << " px, arrow " << arrow_pixels << " px\n";
    EXPECT_GT(ghost_pixels, 150);
    if (disturbed) {
      EXPECT_GT(arrow_pixels, 150);
    } else {
      EXPECT_EQ(arrow_pixels, 0);  // nothing orange to explain
    }
  }
}

// Where a vertical line in `mask` stands within `rect`: the mean column of
// its set pixels, and its height (the most set pixels in one column).
std::pair<double, int> VerticalLineIn(const std::vector<bool>& mask, int width,
                                      const mjrRect& rect) {
  double column_sum = 0;
  int pixels = 0, tallest = 0;
  for (int x = rect.left; x < rect.left + rect.width; ++x) {
    int count = 0;
    for (int y = rect.bottom; y < rect.bottom + rect.height; ++y) {
      count += mask[static_cast<std::size_t>(y) * width + x];
    }
    column_sum += static_cast<double>(x) * count;
    pixels += count;
    tallest = std::max(tallest, count);
  }
  return {pixels > 0 ? column_sum / pixels : -1.0, tallest};
}

TEST_F(VideoFrameTest, PlotCursorColumnMovesWithTime) {
  const TrialRecord record = testing::SyntheticTrial(1.0, 0.01, 0.02, 0.3);
  const TrialReplay replay(record);
  const TrialReplay* panes[] = {&replay, &replay};
  const PaneLayout layout = renderer_->LayoutOfPane(0, 2, true);  // the left
  FrameContent plot = kNothing;
  plot.plot = true;
  FrameContent plot_and_cursor = plot;
  plot_and_cursor.cursor = true;
  std::vector<std::vector<bool>> cursors;
  for (double t : {0.2, 0.5, 0.8}) {
    Frame without, with;
    renderer_->RenderFrame(panes, t, plot, &without);
    renderer_->RenderFrame(panes, t, plot_and_cursor, &with);
    cursors.push_back(FrameDifference(without, with));
  }
  for (const mjrRect& rect : {layout.attitude_plot, layout.error_plot}) {
    std::vector<double> columns;
    for (const std::vector<bool>& cursor : cursors) {
      const auto [column, height] = VerticalLineIn(cursor, kWidth, rect);
      std::cout << "cursor at column " << column << ", " << height
                << " px tall in a plot " << rect.height << " px tall\n";
      EXPECT_GT(height, rect.height / 4);  // a line across the axes
      columns.push_back(column);
    }
    EXPECT_LT(columns[0], columns[1]);
    EXPECT_LT(columns[1], columns[2]);
    // Linear in time: equal steps for equal times, within two pixels.
    EXPECT_NEAR(columns[1] - columns[0], columns[2] - columns[1], 2.0);
    EXPECT_GT(columns[1] - columns[0], rect.width / 6);
  }
}

// Rows of `rect` holding a pixel of colour `rgb`: the trace's height.
int RowsWithColour(const Frame& frame, int width, const mjrRect& rect,
                   const std::array<float, 3>& rgb) {
  int rows = 0;
  for (int y = rect.bottom; y < rect.bottom + rect.height; ++y) {
    rows += PixelsOfColour(frame, width, mjrRect{rect.left, y, rect.width, 1},
                           rgb) > 0;
  }
  return rows;
}

TEST_F(VideoFrameTest, ErrorPlotShowsASmallErrorAsPlainlyAsALargeOne) {
  const PaneLayout layout = renderer_->LayoutOfPane(0, 2, true);
  FrameContent plot = kNothing;
  plot.plot = true;
  const std::array<float, 3> roll = {0.90f, 0.10f, 0.10f};
  std::vector<int> heights;
  for (double amplitude : {1e-4, 0.05}) {
    // Tracking off by amplitude * sin(4 pi t) on roll and pitch.
    TrialRecord record = testing::SyntheticTrial(1.0, 0.01, 0.0, 0.3);
    for (Eigen::Index n = 0; n < record.time_s.size(); ++n) {
      record.output_rad.row(n).head(2).array() +=
          amplitude * std::sin(4 * M_PI * record.time_s(n));
    }
    const TrialReplay replay(record);
    const TrialReplay* panes[] = {&replay, &replay};
    Frame frame;
    renderer_->RenderFrame(panes, 1.0, plot, &frame);
    heights.push_back(RowsWithColour(frame, kWidth, layout.error_plot, roll));
    std::cout << "error amplitude " << amplitude << " rad: trace "
              << heights.back() << " of " << layout.error_plot.height
              << " rows\n";
  }
  // 0.1 mrad fills the error plot's axes as 50 mrad does (the axes are
  // about half the plot's height: its title and tick labels are the rest).
  EXPECT_GT(heights[0], layout.error_plot.height / 4);
  EXPECT_NEAR(heights[0], heights[1], 0.15 * heights[1]);
}

TEST(ErrorAxisTest, ScalesTheLargestErrorIntoAReadableUnit) {
  const ErrorAxis small = ErrorAxisFor(0.0059);
  EXPECT_STREQ(small.unit, "mrad");
  EXPECT_DOUBLE_EQ(small.scale, 1e3);
  EXPECT_NEAR(small.limit, 6.5, 1e-12);  // 1.1 x 5.9, up to two digits
  const ErrorAxis first = ErrorAxisFor(0.096);
  EXPECT_STREQ(first.unit, "mrad");
  EXPECT_NEAR(first.limit, 110, 1e-9);
  EXPECT_STREQ(ErrorAxisFor(0.7).unit, "rad");
  EXPECT_STREQ(ErrorAxisFor(3e-6).unit, "urad");
  EXPECT_STREQ(ErrorAxisFor(0.0).unit, "nrad");
  EXPECT_STREQ(ErrorAxisFor(std::nan("")).unit, "nrad");
  for (double e : {1e-11, 3e-7, 4.9e-4, 0.02, 0.51, 3.0}) {
    const ErrorAxis axis = ErrorAxisFor(e);
    EXPECT_GE(axis.limit, 1.1 * e * axis.scale * (1 - 1e-12)) << e;
    EXPECT_LE(axis.limit, 1.1 * e * axis.scale * 1.1) << e;  // not far above
  }
}

TEST_F(VideoFrameTest, WeakGustArrowShowsOutsideTheBodysSilhouette) {
  const TrialRecord record = testing::SyntheticTrial(1.0, 0.01, 0.0, 0.3);
  const TrialReplay replay(record);
  const TrialReplay* panes[] = {&replay, &replay};
  FrameContent body = kNothing;
  body.body = true;
  FrameContent body_and_arrow = body;
  body_and_arrow.disturbance = true;
  // t 0.49 s: the torque is 7 % of the trial's largest; t 0.1 s: none.
  for (double t : {0.49, 0.1}) {
    Frame empty, body_only, both;
    renderer_->RenderFrame(panes, t, kNothing, &empty);
    renderer_->RenderFrame(panes, t, body, &body_only);
    renderer_->RenderFrame(panes, t, body_and_arrow, &both);
    const std::vector<bool> silhouette = FrameDifference(empty, body_only);
    const std::vector<bool> arrow = FrameDifference(body_only, both);
    int outside = 0;
    for (std::size_t p = 0; p < arrow.size(); ++p) {
      outside += arrow[p] && !silhouette[p];
    }
    std::cout << "t " << t << " s: arrow pixels outside the body " << outside
              << "\n";
    if (t > 0.3) {
      EXPECT_GT(outside, 400);  // 1090 measured (two panes)
    } else {
      EXPECT_EQ(outside, 0);
    }
  }
}

}  // namespace
}  // namespace hbird
