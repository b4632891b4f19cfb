#include "hbird/cli/render_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <thread>

#include "hbird/base/directory_lock.h"
#include "hbird/base/progress_bar.h"
#include "hbird/cli/command_errors.h"
#include "hbird/cli/command_set.h"
#include "hbird/cli/commands.h"
#include "hbird/cli/report_command.h"
#include "hbird/output/run_directory.h"
#include "hbird/render/offscreen_context.h"
#include "hbird/render/render_model.h"
#include "hbird/render/trial_video.h"
#include "hbird/scenario/scenario_file.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;

std::string Stem(const RunDirectory& run, int trial) {
  return fs::path(run.trial_files.at(trial)).stem().string();  // trial_016
}

std::string Absolute(const std::string& path) {
  return fs::absolute(path).lexically_normal().string();
}

// Options that would be silently ignored are refused instead.
void CheckOptionCombinations(const RenderOptions& options,
                             const RenderSettings& settings,
                             const std::vector<int>& trials) {
  if (!options.still_time_s) return;
  if (options.jobs != 0) {
    throw UsageError("--jobs applies to videos; --still renders one frame");
  }
  if (settings.layout == RenderLayout::kSingle && trials.size() != 1) {
    throw UsageError(fmt::format(
        "--still with layout single shows one trial, got {} (use --trials N "
        "or --layout side-by-side)",
        trials.size()));
  }
}

// The still's time must lie in every shown trial's recorded span.
void CheckStillTime(double time_s,
                    const std::vector<const TrialRecord*>& panes) {
  for (const TrialRecord* record : panes) {
    const double first = record->time_s(0);
    const double last = record->time_s(record->time_s.size() - 1);
    if (!(time_s >= first && time_s <= last)) {
      throw UsageError(
          fmt::format("--still {}: outside trial {}, which spans [{}, {}] s",
                      time_s, record->trial, first, last));
    }
  }
}

}  // namespace

std::vector<int> ParseTrialList(const std::string& text, int trials) {
  std::vector<int> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    std::string item = text.substr(start, comma - start);
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    int value = 0;
    if (item == "last") {
      value = trials;
    } else {
      const auto [end, error] =
          std::from_chars(item.data(), item.data() + item.size(), value);
      if (item.empty() || error != std::errc() ||
          end != item.data() + item.size() || value < 1 || value > trials) {
        throw UsageError(fmt::format(
            "--trials {}: expected trial numbers in [1, {}] or last, "
            "separated by commas, got '{}'",
            text, trials, item));
      }
    }
    out.push_back(value);
    start = comma + 1;
  }
  return out;
}

int RenderCommand(const RenderOptions& options, std::ostream& out,
                  std::ostream& err) {
  RunDirectory run;
  RenderSettings settings;
  std::vector<int> trials;
  std::optional<RenderModel> model;
  std::map<int, TrialRecord> records;
  std::optional<DirectoryLock> lock;
  // This block only checks what the user asked for: any error is bad input.
  const int checked = RunReportingErrors(err, kExitBadInput, [&] {
    run = ReadRunDirectory(options.run_directory, options.overrides,
                           options.laws);
    if (run.trial_files.empty()) {
      throw RunDirectoryError(
          fmt::format("'{}': no trial time series to render "
                      "(output.time_series must be on)",
                      options.run_directory));
    }
    settings = run.scenario.render;
    if (options.layout) settings.layout = *options.layout;
    // "last" is the last trial recorded in summary.json (a diverged run
    // stops early); its file must be there.
    const int last = run.trials.empty() ? run.trial_files.rbegin()->first
                                        : run.trials.back().trial;
    if (!options.trials.empty()) {
      trials = ParseTrialList(options.trials, last);
    } else {
      for (int trial : settings.trials) {
        trials.push_back(trial == kLastTrial ? last : trial);
      }
    }
    if (settings.layout == RenderLayout::kSideBySide && trials.size() != 2) {
      throw UsageError(fmt::format(
          "layout side-by-side shows 2 trials, got {} (use --trials A,B or "
          "--layout single)",
          trials.size()));
    }
    CheckOptionCombinations(options, settings, trials);
    return kExitOk;
  });
  if (checked != kExitOk) return checked;

  // Held while the videos are written next to the trial files; busy is not
  // bad input.
  const int locked = RunReportingErrors(err, kExitRuntimeFailure, [&] {
    if (!options.directory_already_locked) lock.emplace(run.path);
    return kExitOk;
  });
  if (locked != kExitOk) return locked;

  // The model, camera and trial files, checked before anything is rendered:
  // a model that does not load, an unknown camera or a trial file that
  // would replay wrongly is bad input.
  const int inputs = RunReportingErrors(err, kExitBadInput, [&] {
    model.emplace(RenderModel::Load(run.scenario.plant.model_file));
    model->CheckCamera(settings.camera);
    for (int trial : trials) {
      if (records.count(trial)) continue;
      TrialRecord record = ReadTrial(run, trial);  // throws if absent
      model->CheckRenderable(record, run.scenario, run.trial_files.at(trial));
      records.emplace(trial, std::move(record));
    }
    return kExitOk;
  });
  if (inputs != kExitOk) return inputs;

  return RunReportingErrors(err, kExitRuntimeFailure, [&]() -> int {
    const VideoLabels labels{run.scenario.name, run.scenario.law.name,
                             run.scenario.trials};
    const bool side_by_side = settings.layout == RenderLayout::kSideBySide;

    if (options.still_time_s) {
      std::vector<const TrialRecord*> panes;
      for (int trial : trials) panes.push_back(&records.at(trial));
      // Bad input found only once the trials are read.
      const int in_span = RunReportingErrors(err, kExitBadInput, [&] {
        CheckStillTime(*options.still_time_s, panes);
        return kExitOk;
      });
      if (in_span != kExitOk) return in_span;
      const std::string path =
          !options.output_file.empty()
              ? options.output_file
              : (fs::path(run.path) /
                 fmt::format("{}{}_t{:.2f}s.png", Stem(run, trials[0]),
                             side_by_side
                                 ? "_vs_" + Stem(run, trials[1]).substr(6)
                                 : "",
                             *options.still_time_s))
                    .string();
      RenderStill(model->get(), settings, labels, panes, *options.still_time_s,
                  path);
      out << "still: " << Absolute(path) << "\n";
      return kExitOk;
    }

    std::vector<VideoRequest> requests;
    const double duration_s = run.scenario.timing.trial_length_s;
    if (side_by_side) {
      requests.push_back(
          {{&records.at(trials[0]), &records.at(trials[1])},
           (fs::path(run.path) / fmt::format("trials_{}_vs_{}.mp4",
                                             Stem(run, trials[0]).substr(6),
                                             Stem(run, trials[1]).substr(6)))
               .string(),
           duration_s});
    } else {
      for (int trial : trials) {
        requests.push_back(
            {{&records.at(trial)},
             (fs::path(run.path) / (Stem(run, trial) + ".mp4")).string(),
             duration_s});
      }
    }
    if (!options.output_file.empty()) {
      if (requests.size() != 1) {
        PrintError(err, fmt::format("--out names one file, but {} videos were "
                                    "asked for (use --layout side-by-side or "
                                    "one trial)",
                                    requests.size()));
        return kExitBadInput;
      }
      requests[0].path = options.output_file;
    }
    const int jobs =
        options.jobs > 0
            ? options.jobs
            : std::max(
                  1, static_cast<int>(std::thread::hardware_concurrency()) / 2);
    ProgressBar progress(err, TotalFrames(requests, settings.fps), "frames",
                         IsTerminal(err), ProgressBar::OffTerminal::kSilent,
                         options.quiet);
    const std::vector<VideoStats> stats =
        RenderVideos(model->get(), settings, labels, requests, jobs, &progress);
    for (std::size_t i = 0; i < requests.size(); ++i) {
      out << fmt::format(
          "video: {} ({} frames, {}x{}, {} fps; rendered in {:.1f} s, {:.1f} "
          "frames/s)\n",
          Absolute(requests[i].path), stats[i].frames, settings.width_px,
          settings.height_px, settings.fps, stats[i].elapsed_s,
          stats[i].frames / std::max(stats[i].elapsed_s, 1e-9));
    }
    // Videos in the run directory: its page links them now, written under
    // the lock render holds (or its caller's), so no writer gets between.
    if (options.update_report && options.output_file.empty()) {
      return WriteReportsAfterRun({run.path,
                                   false,
                                   {},
                                   /*directory_already_locked=*/true},
                                  err);
    }
    return kExitOk;
  });
}

void AddRenderCommand(CommandSet& commands) {
  struct Options {
    RenderOptions render;
    std::string layout;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = commands.Add(
      "render", "Render videos of a run directory from its recorded states",
      [options](CommandContext& context) {
        RenderOptions render = options->render;
        if (!options->layout.empty()) {
          render.layout = options->layout == "single"
                              ? RenderLayout::kSingle
                              : RenderLayout::kSideBySide;
        }
        render.laws = &context.laws;
        return RenderCommand(render, context.out, context.err);
      });
  commands.AddLawOptions(command);
  RenderOptions& render = options->render;
  command
      ->add_option("RUN_DIR", render.run_directory,
                   "Run directory written by hbird run")
      ->required();
  command->add_option("--trials", render.trials,
                      "Trials to render, e.g. 1,16 or 1,last (default: "
                      "render.trials)");
  command
      ->add_option("--layout", options->layout,
                   "single (a video per trial) or side-by-side (two trials "
                   "in one video); default: render.layout")
      ->check(CLI::IsMember({"single", "side-by-side"}));
  command->add_option("-o,--out", render.output_file,
                      "Output file (one video or still only)");
  command->add_option("--still", render.still_time_s,
                      "Write one PNG frame at this time (s, within the "
                      "trial) instead of a video");
  command
      ->add_option("--jobs,-j", render.jobs,
                   "Videos rendered at once (default: one per 2 cores; not "
                   "with --still)")
      ->check(CLI::Range(1, 256));
  command->add_flag("--quiet,-q", render.quiet,
                    "No progress bar (shown only when stderr is a terminal)");
  CommandSet::AddSetOption(command, &render.overrides,
                           "Override a setting of the run's scenario, e.g. "
                           "--set render.width_px=1280 (repeatable)");
}

}  // namespace hbird
