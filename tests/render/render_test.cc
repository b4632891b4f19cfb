// Off-screen rendering and video encoding, with DISPLAY unset: videos decode
// back to what was asked for, the ghost sits on the body exactly when
// tracking is perfect, and failures leave no file behind.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>
#include <string>
#include <vector>

#include "hbird/render/ffmpeg_handles.h"
#include "hbird/render/offscreen_context.h"
#include "hbird/render/plot_lines.h"
#include "hbird/render/trial_renderer.h"
#include "hbird/render/trial_video.h"
#include "hbird/render/video_encoder.h"
#include "tests/support/file_text.h"
#include "tests/support/render_test_support.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

namespace fs = std::filesystem;

// Encoder temporaries beside `path`: private workspaces
// (DIR/.hbird-work-XXXXXX) and any PATH.tmp.* of older encoders.
int TemporariesOf(const std::string& path) {
  const fs::path file(path);
  if (!fs::is_directory(file.parent_path())) return 0;
  const std::string prefix = file.filename().string() + ".tmp";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(file.parent_path())) {
    const std::string name = entry.path().filename().string();
    count += name.rfind(prefix, 0) == 0 || name.rfind(".hbird-work-", 0) == 0;
  }
  return count;
}

struct DecodedVideo {
  AVCodecID codec = AV_CODEC_ID_NONE;
  int width = 0;
  int height = 0;
  AVPixelFormat pixel_format = AV_PIX_FMT_NONE;
  double fps = 0;
  std::vector<std::vector<std::uint8_t>> luma;  // one plane per frame
};

// Decodes every frame of `path` with libavformat / libavcodec.
DecodedVideo Decode(const std::string& path) {
  DecodedVideo video;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) {
    ADD_FAILURE() << "cannot open " << path;
    return video;
  }
  const UniqueAvInputFormat format_owner(format);
  EXPECT_GE(avformat_find_stream_info(format, nullptr), 0);
  const int stream =
      av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  EXPECT_GE(stream, 0);
  if (stream < 0) return video;
  const AVCodecParameters* parameters = format->streams[stream]->codecpar;
  video.codec = parameters->codec_id;
  video.width = parameters->width;
  video.height = parameters->height;
  video.pixel_format = static_cast<AVPixelFormat>(parameters->format);
  video.fps = av_q2d(format->streams[stream]->r_frame_rate);
  const AVCodec* decoder = avcodec_find_decoder(parameters->codec_id);
  EXPECT_NE(decoder, nullptr);
  if (decoder == nullptr) return video;
  const UniqueAvCodecContext context(avcodec_alloc_context3(decoder));
  avcodec_parameters_to_context(context.get(), parameters);
  EXPECT_GE(avcodec_open2(context.get(), decoder, nullptr), 0);
  const UniqueAvPacket packet(av_packet_alloc());
  const UniqueAvFrame frame(av_frame_alloc());
  auto drain = [&] {
    while (avcodec_receive_frame(context.get(), frame.get()) == 0) {
      std::vector<std::uint8_t> plane;
      for (int y = 0; y < frame->height; ++y) {
        const std::uint8_t* row = frame->data[0] + y * frame->linesize[0];
        plane.insert(plane.end(), row, row + frame->width);
      }
      video.luma.push_back(std::move(plane));
    }
  };
  while (av_read_frame(format, packet.get()) >= 0) {
    if (packet->stream_index == stream) {
      avcodec_send_packet(context.get(), packet.get());
      drain();
    }
    av_packet_unref(packet.get());
  }
  avcodec_send_packet(context.get(), nullptr);
  drain();
  return video;
}

double StdDev(const std::vector<std::uint8_t>& values) {
  double sum = 0, sum_sq = 0;
  for (std::uint8_t v : values) {
    sum += v;
    sum_sq += static_cast<double>(v) * v;
  }
  const double mean = sum / values.size();
  return std::sqrt(std::max(0.0, sum_sq / values.size() - mean * mean));
}

double MeanAbsDifference(const std::vector<std::uint8_t>& a,
                         const std::vector<std::uint8_t>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += std::abs(a[i] - b[i]);
  return sum / a.size();
}

class RenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // Headless by construction: nothing may need an X server.
    unsetenv("DISPLAY");
    unsetenv("WAYLAND_DISPLAY");
    char error[1000] = "";
    model_.reset(mj_loadXML(testing::ShippedModelPath().c_str(), nullptr, error,
                            sizeof error));
    ASSERT_TRUE(model_) << error;
    settings_.width_px = 160;
    settings_.height_px = 120;
    settings_.fps = 30;
    settings_.layout = RenderLayout::kSingle;
  }

  std::string Path(const std::string& name) const {
    return (directory_ / name).string();
  }

  UniqueMjModel model_;
  testing::TemporaryDirectory temp_dir_{"hbird_render_"};
  const fs::path directory_ = temp_dir_.path();
  RenderSettings settings_;
  VideoLabels labels_{"test", "norm-optimal", 16};
};

TEST_F(RenderTest, VideoDecodesToTheFramesResolutionAndCodecAskedFor) {
  const TrialRecord record = testing::SyntheticTrial(1.0, 0.01, 0.0, 0.4);
  const VideoRequest request{{&record}, Path("clip.mp4"), 1.0};
  ASSERT_EQ(getenv("DISPLAY"), nullptr);
  const VideoStats stats =
      RenderVideo(model_.get(), settings_, labels_, request);
  EXPECT_EQ(stats.frames, 30);

  const DecodedVideo video = Decode(request.path);
  EXPECT_EQ(video.codec, AV_CODEC_ID_H264);
  EXPECT_EQ(video.width, 160);
  EXPECT_EQ(video.height, 120);
  EXPECT_EQ(video.pixel_format, AV_PIX_FMT_YUV420P);
  EXPECT_DOUBLE_EQ(video.fps, 30.0);
  ASSERT_EQ(video.luma.size(), 30u);  // duration x fps
  for (const auto& frame : video.luma) EXPECT_GT(StdDev(frame), 10.0);
  // The body turns by 0.8 rad peak to peak: frames differ over time.
  EXPECT_GT(MeanAbsDifference(video.luma.front(), video.luma[7]), 0.5);
  EXPECT_EQ(TemporariesOf(request.path), 0);
}

// Pixels where `a` and `b` differ (a mask of what one part drew).
std::vector<bool> Changed(const std::vector<std::uint8_t>& a,
                          const std::vector<std::uint8_t>& b) {
  std::vector<bool> mask(a.size() / 3);
  for (std::size_t p = 0; p < mask.size(); ++p) {
    int difference = 0;
    for (int c = 0; c < 3; ++c)
      difference += std::abs(a[3 * p + c] - b[3 * p + c]);
    mask[p] = difference > 24;
  }
  return mask;
}

// What the ghost tests draw: the scene without body and ghost, with the
// body only, and with `third` (the ghost alone, or body and ghost).
struct GhostFrames {
  std::vector<std::uint8_t> empty, body, third;
};

// The frames at the reference's peak (0.3 rad roll and pitch) of a
// synthetic trial `offset_rad` off it, at 320x240 without shadows or
// reflections (a shadow or mirror image is not the body).
GhostFrames RenderGhostFrames(const mjModel* model, RenderSettings settings,
                              const VideoLabels& labels, double offset_rad,
                              bool third_has_body) {
  settings.width_px = 320;
  settings.height_px = 240;
  settings.shadows = false;
  settings.reflections = false;
  const TrialRecord record =
      testing::SyntheticTrial(1.0, 0.01, offset_rad, 0.3);
  const TrialReplay replay(record);
  const TrialReplay* panes[] = {&replay};
  TrialRenderer renderer(model, settings, labels);
  const FrameContent nothing{false, false, false, false, false};
  FrameContent body_only = nothing;
  body_only.body = true;
  FrameContent third = nothing;
  third.body = third_has_body;
  third.ghost = true;
  GhostFrames frames;
  const double t = 0.25;
  renderer.RenderFrame(panes, t, nothing, &frames.empty);
  renderer.RenderFrame(panes, t, body_only, &frames.body);
  renderer.RenderFrame(panes, t, third, &frames.third);
  return frames;
}

// Intersection over union of the body's and the ghost's pixels.
double GhostBodyOverlap(const mjModel* model, const RenderSettings& settings,
                        const VideoLabels& labels, double offset_rad) {
  const GhostFrames frames = RenderGhostFrames(
      model, settings, labels, offset_rad, /*third_has_body=*/false);
  const std::vector<bool> body_mask = Changed(frames.empty, frames.body);
  const std::vector<bool> ghost_mask = Changed(frames.empty, frames.third);
  int both = 0, either = 0, body_pixels = 0;
  for (std::size_t p = 0; p < body_mask.size(); ++p) {
    both += body_mask[p] && ghost_mask[p];
    either += body_mask[p] || ghost_mask[p];
    body_pixels += body_mask[p];
  }
  EXPECT_GT(body_pixels, 500);  // the body is in view
  std::cout << "offset " << offset_rad << " rad: ghost/body overlap "
            << static_cast<double>(both) / either << "\n";
  return either > 0 ? static_cast<double>(both) / either : 0.0;
}

TEST_F(RenderTest, GhostCoversTheBodyWhenTrackingIsPerfect) {
  // About 0.98 measured; the rest is the ghost's margin against z-fighting.
  EXPECT_GT(GhostBodyOverlap(model_.get(), settings_, labels_, 0.0), 0.9);
}

TEST_F(RenderTest, GhostLeavesTheBodyUnderAnAttitudeOffset) {
  // 0.3 rad on roll and on pitch (about 0.42 rad about the diagonal): the
  // large prop discs still cross in the image, about 0.64 measured.
  const double perfect = GhostBodyOverlap(model_.get(), settings_, labels_, 0);
  const double offset = GhostBodyOverlap(model_.get(), settings_, labels_, 0.3);
  EXPECT_LT(offset, 0.75);
  EXPECT_LT(offset, perfect - 0.2);
}

// Pixels the ghost adds outside the body: its silhouette where the body is
// not, the part of the ghost a viewer can tell from the body.
int GhostPixelsOutsideTheBody(const mjModel* model,
                              const RenderSettings& settings,
                              const VideoLabels& labels, double offset_rad) {
  const GhostFrames frames = RenderGhostFrames(
      model, settings, labels, offset_rad, /*third_has_body=*/true);
  const std::vector<bool> body_mask = Changed(frames.empty, frames.body);
  const std::vector<bool> ghost_mask = Changed(frames.body, frames.third);
  int outside = 0;
  for (std::size_t p = 0; p < body_mask.size(); ++p) {
    outside += ghost_mask[p] && !body_mask[p];
  }
  std::cout << "offset " << offset_rad << " rad: ghost pixels outside the "
            << "body " << outside << " of " << body_mask.size() << "\n";
  return outside;
}

TEST_F(RenderTest, GhostIsVisibleAtATenthOfARadianOfError) {
  // At perfect tracking the ghost shows only as its thin margin around the
  // body (about 160 px measured); at 0.1 rad on roll and pitch its tilted
  // prop discs stand out beside the body's (about 470 px): more than 0.4 %
  // of a 320x240 frame and twice the perfect margin. (The former cyan ghost,
  // 3 % larger than the body, showed more beside the body at 0 than at
  // 0.1 rad: 904 px against 831.)
  const int perfect =
      GhostPixelsOutsideTheBody(model_.get(), settings_, labels_, 0.0);
  const int offset =
      GhostPixelsOutsideTheBody(model_.get(), settings_, labels_, 0.1);
  EXPECT_GT(offset, 320 * 240 * 4 / 1000);
  EXPECT_GT(offset, 2 * perfect);
}

std::vector<std::string> Legend(std::span<const TrialRecord* const> panes) {
  std::vector<std::string> names;
  for (const PlotLine& line : PlotLinesFor(PlottedChannels(panes))) {
    names.push_back(line.legend);
  }
  return names;
}

TEST(PlotLinesTest, LegendListsExactlyTheChannelsWithAReference) {
  using Names = std::vector<std::string>;
  TrialRecord roll_and_pitch = testing::SyntheticTrial(1.0, 0.01, 0.0, 0.2);
  const TrialRecord* one[] = {&roll_and_pitch};
  EXPECT_EQ(Legend(one), (Names{"roll ref", "roll", "pitch ref", "pitch"}));

  // Only yaw has a reference; roll and pitch stay at rest.
  TrialRecord yaw_only = testing::SyntheticTrial(1.0, 0.01, 0.0, 0.0);
  yaw_only.reference_rad.col(2).setConstant(0.05);
  const TrialRecord* yaw[] = {&yaw_only};
  EXPECT_EQ(Legend(yaw), (Names{"yaw ref", "yaw"}));

  // No reference at all, but pitch is pushed by 0.05 rad: it is shown (a
  // regulation trial); roll moving by 1e-4 rad (noise) is not.
  TrialRecord regulation = testing::SyntheticTrial(1.0, 0.01, 0.0, 0.0);
  regulation.output_rad(50, 1) = 0.05;
  regulation.output_rad(50, 0) = 1e-4;
  const TrialRecord* pushed[] = {&regulation};
  EXPECT_EQ(Legend(pushed), (Names{"pitch ref", "pitch"}));

  // Side by side: one legend, the union of both panes, in channel order.
  const TrialRecord* both[] = {&yaw_only, &regulation};
  EXPECT_EQ(Legend(both), (Names{"pitch ref", "pitch", "yaw ref", "yaw"}));

  const TrialRecord still = testing::SyntheticTrial(1.0, 0.01, 0.0, 0.0);
  const TrialRecord* none[] = {&still};
  EXPECT_TRUE(Legend(none).empty());
}

TEST(PlotLinesTest, ReferenceIsAPaleShadeOfItsResponsesColour) {
  const int channels[] = {0, 1, 2};
  const std::vector<PlotLine> lines = PlotLinesFor(channels);
  ASSERT_EQ(lines.size(), 6u);
  for (std::size_t i = 0; i < lines.size(); i += 2) {
    const PlotLine& reference = lines[i];
    const PlotLine& response = lines[i + 1];
    EXPECT_TRUE(reference.reference);
    EXPECT_FALSE(response.reference);
    EXPECT_EQ(reference.channel, response.channel);
    float reference_sum = 0, response_sum = 0;
    for (int c = 0; c < 3; ++c) {
      EXPECT_GE(reference.rgb[c], response.rgb[c]);  // lighter in every band
      reference_sum += reference.rgb[c];
      response_sum += response.rgb[c];
    }
    EXPECT_GT(reference_sum, response_sum + 0.5f);
    // Channels differ in colour.
    if (i > 0) EXPECT_NE(lines[i].rgb, lines[i - 1].rgb);
  }
  EXPECT_NE(lines[1].rgb, lines[3].rgb);
  EXPECT_NE(lines[3].rgb, lines[5].rgb);
}

TEST(PlotLinesTest, RangeCoversReferenceAndResponseOfThePlottedChannels) {
  TrialRecord record = testing::SyntheticTrial(1.0, 0.01, 0.05, 0.2);
  record.output_rad(10, 2) = 3.0;  // yaw, not plotted below
  const int roll_pitch[] = {0, 1};
  const std::array<double, 2> range = PlotRangeRad(record, roll_pitch);
  EXPECT_NEAR(range[0], -0.2, 1e-3);        // the reference's trough
  EXPECT_NEAR(range[1], 0.2 + 0.05, 1e-3);  // the response's peak
}

TEST_F(RenderTest, UnwritablePathIsAClearErrorAndLeavesNoFile) {
  const std::string blocker = Path("a_file");
  std::ofstream(blocker) << "x";
  // A directory that cannot exist (a file is in the way; root or not).
  const std::string path = blocker + "/clip.mp4";
  const TrialRecord record = testing::SyntheticTrial(1.0, 0.01, 0.0);
  try {
    RenderVideo(model_.get(), settings_, labels_, {{&record}, path, 1.0});
    FAIL() << "expected an error";
  } catch (const std::exception& error) {
    EXPECT_THAT(std::string(error.what()),
                HasSubstr("cannot write '" + path + "'"))
        << error.what();
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(TemporariesOf(path), 0);
}

TEST_F(RenderTest, ResolutionBeyondTheGlContextIsAClearErrorAndLeavesNoFile) {
  settings_.width_px = 40000;  // beyond any renderbuffer; checked before MuJoCo
  const std::string path = Path("huge.mp4");
  const TrialRecord record = testing::SyntheticTrial(1.0, 0.01, 0.0);
  try {
    RenderVideo(model_.get(), settings_, labels_, {{&record}, path, 1.0});
    FAIL() << "expected an error";
  } catch (const RenderError& error) {
    EXPECT_THAT(
        std::string(error.what()),
        HasSubstr("resolution 40000x120 exceeds what the GL context allows"))
        << error.what();
  }
  EXPECT_TRUE(fs::is_empty(directory_));
}

TEST_F(RenderTest, UnknownCameraNamesTheModelsCameras) {
  settings_.camera = "side";
  try {
    TrialRenderer renderer(model_.get(), settings_, labels_);
    FAIL() << "expected an error";
  } catch (const RenderError& error) {
    EXPECT_STREQ(error.what(),
                 "render.camera: no camera 'side' in the model (cameras: "
                 "stand, top, free)");
  }
}

// One GL context per thread: two videos rendered at once are byte-identical
// to the same videos rendered one after the other.
TEST_F(RenderTest, ParallelRenderingMatchesSerialRendering) {
  const TrialRecord a = testing::SyntheticTrial(0.5, 0.01, 0.0, 0.3, 1);
  const TrialRecord b = testing::SyntheticTrial(0.5, 0.01, 0.2, 0.3, 2);
  settings_.layout = RenderLayout::kSideBySide;
  std::vector<VideoRequest> serial = {{{&a, &b}, Path("s1.mp4"), 0.5},
                                      {{&b}, Path("s2.mp4"), 0.5}};
  std::vector<VideoRequest> parallel = {{{&a, &b}, Path("p1.mp4"), 0.5},
                                        {{&b}, Path("p2.mp4"), 0.5}};
  RenderVideos(model_.get(), settings_, labels_, serial, 1);
  RenderVideos(model_.get(), settings_, labels_, parallel, 2);
  for (int i = 0; i < 2; ++i) {
    const DecodedVideo s = Decode(serial[i].path);
    const DecodedVideo p = Decode(parallel[i].path);
    ASSERT_EQ(s.luma.size(), 15u);
    ASSERT_EQ(p.luma.size(), 15u);
    for (std::size_t f = 0; f < s.luma.size(); ++f) {
      EXPECT_EQ(MeanAbsDifference(s.luma[f], p.luma[f]), 0.0) << "frame " << f;
    }
  }
  EXPECT_NE(testing::FileText(serial[0].path),
            testing::FileText(serial[1].path));
}

TEST_F(RenderTest, EncoderAbandonedBeforeFinishLeavesNoFile) {
  const std::string path = Path("abandoned.mp4");
  {
    VideoEncoder encoder(path, VideoFormat{64, 48, 30});
    std::vector<std::uint8_t> grey(64 * 48 * 3, 128);
    encoder.AddFrame(grey);
    EXPECT_TRUE(fs::exists(encoder.temporary_path()));
    EXPECT_EQ(TemporariesOf(path), 1);
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(TemporariesOf(path), 0);
}

// Two writers of one video (two renders racing for a file) each encode into
// a temporary of their own: the one that finishes last leaves a whole video,
// never frames of both in one file.
TEST_F(RenderTest, TwoEncodersOfOnePathKeepSeparateTemporaries) {
  const std::string path = Path("raced.mp4");
  VideoEncoder first(path, VideoFormat{64, 48, 30});
  VideoEncoder second(path, VideoFormat{64, 48, 30});
  EXPECT_NE(first.temporary_path(), second.temporary_path());
  const std::vector<std::uint8_t> dark(64 * 48 * 3, 40);
  const std::vector<std::uint8_t> light(64 * 48 * 3, 220);
  for (int i = 0; i < 5; ++i) first.AddFrame(dark);
  for (int i = 0; i < 9; ++i) second.AddFrame(light);
  first.Finish();
  second.Finish();
  const DecodedVideo video = Decode(path);
  ASSERT_EQ(video.luma.size(), 9u);
  for (const auto& frame : video.luma) {
    const double mean =
        std::accumulate(frame.begin(), frame.end(), 0.0) / frame.size();
    EXPECT_GT(mean, 150.0);  // the light frames only
  }
  EXPECT_EQ(TemporariesOf(path), 0);
}

TEST_F(RenderTest, OddVideoSizeIsRejected) {
  EXPECT_THROW(VideoEncoder(Path("odd.mp4"), VideoFormat{65, 48, 30}),
               std::runtime_error);
  EXPECT_TRUE(fs::is_empty(directory_));
}

}  // namespace
}  // namespace hbird
