// Rendering throughput against raw OSMesa, in one run so the ratios hold
// on a shared machine. Per frame, alternating, so load changes hit both:
//  - raw: OSMesa and MuJoCo alone: mjv_updateScene + mjr_render of the
//    model in each pane's viewport (one, or two half-width ones side by
//    side), same size, camera and flags, and one mjr_readPixels;
//  - frames: hbird's frames as `hbird render` draws them (ghost, arrow,
//    titles, numbers, legend, both inset plots with their cursor; one or two
//    panes), read back, not encoded: frames_vs_raw;
//  - scene: the same without the 2D parts: the same MuJoCo calls as raw
//    plus the ghost's and the arrow's geoms, so frames_vs_scene is what
//    hbird's own drawing (text, legend, plots) costs and scene_vs_raw what
//    the ghost and arrow cost MuJoCo.
// Then, in alternating rounds, the frames through the H.264 encoder thread
// (encoded_vs_raw: what `hbird render` delivers on these 2 cores). Then a
// 16-trial paper_gilc run's trials 1 and 16 side by side, as `hbird render`
// would.
#include <benchmark/benchmark.h>
#include <stdlib.h>

#include <chrono>
#include <filesystem>
#include <memory>

#include "hbird/output/run_directory.h"
#include "hbird/output/run_writer.h"
#include "hbird/render/offscreen_context.h"
#include "hbird/render/trial_renderer.h"
#include "hbird/render/trial_video.h"
#include "hbird/render/video_encoder.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/trial/campaign.h"
#include "tests/support/render_test_support.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kFramesPerRound = 30;  // 1 s of video at 30 fps

UniqueMjModel LoadStand() {
  char error[1000] = "";
  return UniqueMjModel(mj_loadXML(testing::ShippedModelPath().c_str(), nullptr,
                                  error, sizeof error));
}

double Seconds(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The model's own scene, rendered and read back by MuJoCo on OSMesa with
// nothing of hbird's: the baseline.
class RawRenderer {
 public:
  RawRenderer(const mjModel* model, int width, int height, bool shadows)
      : model_(model),
        width_(width),
        height_(height),
        context_(model, width, height),
        data_(MakeData(model)),
        rgb_(static_cast<std::size_t>(width) * height * 3) {
    mjv_defaultScene(&scene_);
    mjv_makeScene(model, &scene_, 500);
    scene_.flags[mjRND_SHADOW] = shadows;
    scene_.flags[mjRND_REFLECTION] = shadows;
    mjv_defaultOption(&option_);
    mjv_defaultCamera(&camera_);
    camera_.type = mjCAMERA_FIXED;
    camera_.fixedcamid = mj_name2id(model, mjOBJ_CAMERA, "stand");
  }
  ~RawRenderer() { mjv_freeScene(&scene_); }

  // One render per pane (side by side: two half-width viewports, as the
  // frame has), then one read-back.
  void Frame(const TrialRecord& record, int i, int panes) {
    context_.MakeCurrent();
    const int n = (i * 3) % static_cast<int>(record.qpos.rows());
    for (int pane = 0; pane < panes; ++pane) {
      for (int j = 0; j < 4; ++j) data_->qpos[j] = record.qpos(n, j);
      mj_kinematics(model_, data_.get());
      mj_camlight(model_, data_.get());
      mjv_updateScene(model_, data_.get(), &option_, nullptr, &camera_,
                      mjCAT_ALL, &scene_);
      const int left = width_ * pane / panes;
      const int right = width_ * (pane + 1) / panes;
      mjr_render(mjrRect{left, 0, right - left, height_}, &scene_,
                 context_.context());
    }
    context_.ReadPixels(rgb_.data());
  }

 private:
  const mjModel* model_;
  int width_, height_;
  OffscreenContext context_;
  UniqueMjData data_;
  mjvScene scene_;
  mjvOption option_;
  mjvCamera camera_;
  std::vector<unsigned char> rgb_;
};

RenderSettings BenchSettings(int width, int height, bool shadows,
                             bool side_by_side) {
  RenderSettings settings;
  settings.width_px = width;
  settings.height_px = height;
  settings.shadows = shadows;
  settings.reflections = shadows;
  settings.layout =
      side_by_side ? RenderLayout::kSideBySide : RenderLayout::kSingle;
  return settings;
}

void BM_RenderThroughput(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  const int height = static_cast<int>(state.range(1));
  const bool shadows = state.range(2) != 0;
  const bool side_by_side = state.range(3) != 0;
  unsetenv("DISPLAY");
  const UniqueMjModel model = LoadStand();
  // Trials 1 and 16 as far as the frame can tell: an error, a gust.
  const TrialRecord first = testing::SyntheticTrial(10.0, 0.01, 0.1, 0.2, 1);
  const TrialRecord last = testing::SyntheticTrial(10.0, 0.01, 1e-3, 0.2, 16);
  const TrialReplay a(first), b(last);
  std::vector<const TrialReplay*> panes = {&a};
  if (side_by_side) panes.push_back(&b);
  const RenderSettings settings =
      BenchSettings(width, height, shadows, side_by_side);
  RawRenderer raw(model.get(), width, height, shadows);
  TrialRenderer renderer(model.get(), settings, {"bench", "norm-optimal", 16});
  FrameContent scene_only;
  scene_only.overlay = false;
  scene_only.plot = false;
  const std::string path =
      (fs::temp_directory_path() / "hbird_render_bench.mp4").string();
  std::vector<std::uint8_t> rgb;
  double raw_s = 0, frames_s = 0, scene_s = 0, round_raw_s = 0, encoded_s = 0;
  int frame = 0;
  for (auto _ : state) {
    for (int i = 0; i < kFramesPerRound; ++i, ++frame) {
      const double t = frame / 30.0;
      auto start = Clock::now();
      raw.Frame(first, frame, static_cast<int>(panes.size()));
      raw_s += Seconds(start);
      start = Clock::now();
      renderer.RenderFrame(panes, t, FrameContent{}, &rgb);
      frames_s += Seconds(start);
      start = Clock::now();
      renderer.RenderFrame(panes, t, scene_only, &rgb);
      scene_s += Seconds(start);
    }
    // Encoding runs on its own thread: rounds, not frames, alternate.
    auto start = Clock::now();
    for (int i = 0; i < kFramesPerRound; ++i) {
      raw.Frame(first, i, static_cast<int>(panes.size()));
    }
    round_raw_s += Seconds(start);
    start = Clock::now();
    {
      VideoEncoder encoder(path, VideoFormat{width, height, settings.fps});
      for (int i = 0; i < kFramesPerRound; ++i) {
        renderer.RenderFrame(panes, i / 30.0, FrameContent{}, &rgb);
        encoder.AddFrame(rgb);
      }
      encoder.Finish();  // the encoder's tail counts too
    }
    encoded_s += Seconds(start);
  }
  fs::remove(path);
  const double frames =
      static_cast<double>(state.iterations()) * kFramesPerRound;
  state.counters["raw_fps"] = frames / raw_s;
  state.counters["frames_fps"] = frames / frames_s;
  state.counters["scene_fps"] = frames / scene_s;
  state.counters["encoded_fps"] = frames / encoded_s;
  state.counters["frames_vs_raw"] = raw_s / frames_s;
  state.counters["scene_vs_raw"] = raw_s / scene_s;
  state.counters["frames_vs_scene"] = scene_s / frames_s;
  state.counters["encoded_vs_raw"] = round_raw_s / encoded_s;
}
BENCHMARK(BM_RenderThroughput)
    ->ArgNames({"w", "h", "shadows", "side_by_side"})
    ->Args({640, 480, 1, 1})
    ->Args({640, 480, 1, 0})
    ->Args({1280, 720, 1, 1})
    ->Args({1280, 720, 1, 0})
    ->Args({640, 480, 0, 1})
    ->Iterations(2)
    ->Unit(benchmark::kSecond);

// Where a side-by-side frame's time goes: the frame with one part left out
// at a time, and raw OSMesa, alternating frame by frame in one run. Each
// part's cost is the full frame's time less the time without it (ms per
// frame): ghost_ms, arrow_ms, plots_ms, text_ms (titles, numbers, colour
// legend); bare_ms is hbird's frame with none of them (raw's work).
void BM_RenderCostBreakdown(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  const int height = static_cast<int>(state.range(1));
  constexpr int kFrames = 15;
  unsetenv("DISPLAY");
  const UniqueMjModel model = LoadStand();
  const TrialRecord first = testing::SyntheticTrial(10.0, 0.01, 0.1, 0.2, 1);
  const TrialRecord last = testing::SyntheticTrial(10.0, 0.01, 1e-3, 0.2, 16);
  const TrialReplay a(first), b(last);
  const std::vector<const TrialReplay*> panes = {&a, &b};
  RawRenderer raw(model.get(), width, height, true);
  TrialRenderer renderer(model.get(), BenchSettings(width, height, true, true),
                         {"bench", "norm-optimal", 16});
  FrameContent no_ghost, no_arrow, no_plots, no_text, bare;
  no_ghost.ghost = false;
  no_arrow.disturbance = false;
  no_plots.plot = false;
  no_text.overlay = false;
  bare.ghost = bare.disturbance = bare.plot = bare.overlay = false;
  const std::vector<FrameContent> variants = {
      FrameContent{}, no_ghost, no_arrow, no_plots, no_text, bare};
  std::vector<double> seconds(variants.size(), 0.0);
  double raw_s = 0;
  std::vector<std::uint8_t> rgb;
  int frame = 0;
  for (auto _ : state) {
    for (int i = 0; i < kFrames; ++i, ++frame) {
      auto start = Clock::now();
      raw.Frame(first, frame, 2);
      raw_s += Seconds(start);
      for (std::size_t v = 0; v < variants.size(); ++v) {
        start = Clock::now();
        renderer.RenderFrame(panes, frame / 30.0, variants[v], &rgb);
        seconds[v] += Seconds(start);
      }
    }
  }
  const double ms = 1e3 / (static_cast<double>(state.iterations()) * kFrames);
  state.counters["raw_ms"] = raw_s * ms;
  state.counters["frame_ms"] = seconds[0] * ms;
  state.counters["ghost_ms"] = (seconds[0] - seconds[1]) * ms;
  state.counters["arrow_ms"] = (seconds[0] - seconds[2]) * ms;
  state.counters["plots_ms"] = (seconds[0] - seconds[3]) * ms;
  state.counters["text_ms"] = (seconds[0] - seconds[4]) * ms;
  state.counters["bare_ms"] = seconds[5] * ms;
}
BENCHMARK(BM_RenderCostBreakdown)
    ->ArgNames({"w", "h"})
    ->Args({640, 480})
    ->Args({1280, 720})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

// A real 16-trial paper_gilc run, then trials 1 and 16 side by side at the
// scenario's defaults (640x480, 30 fps, shadows on), 10 s = 300 frames.
void BM_SideBySide16Trials(benchmark::State& state) {
  unsetenv("DISPLAY");
  const std::string directory =
      (fs::temp_directory_path() / "hbird_render_bench_run").string();
  LawRegistry laws = LawRegistry::Builtin();
  Scenario scenario = LoadScenarioFile(
      std::string(HBIRD_SOURCE_DIR) + "/scenarios/paper_gilc.yaml", laws);
  {
    RunWriter writer(scenario, directory);
    const CampaignResult result = RunCampaign(
        scenario, laws,
        [&](const TrialRecord& record, const TrialMetrics& metrics) {
          writer.AddTrial(record, metrics);
        });
    writer.Finish(result, 0.0);
  }
  const RunDirectory run = ReadRunDirectory(directory);
  const TrialRecord first = ReadTrial(run, 1);
  const TrialRecord last = ReadTrial(run, 16);
  const UniqueMjModel model = LoadStand();
  const VideoRequest request{{&first, &last},
                             directory + "/trials_001_vs_016.mp4",
                             scenario.timing.trial_length_s};
  VideoStats stats;
  for (auto _ : state) {
    stats = RenderVideo(model.get(), run.scenario.render,
                        {scenario.name, scenario.law.name, scenario.trials},
                        request);
  }
  state.counters["frames"] = stats.frames;
  state.counters["fps"] = stats.frames / stats.elapsed_s;
  fs::remove_all(directory);
}
BENCHMARK(BM_SideBySide16Trials)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace hbird
