// The schema's cross-field checks (declared in scenario_schema.h): rules
// that involve more than one key, the law registry, or the file system.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <utility>

#include "hbird/laws/law_config.h"
#include "hbird/scenario/scenario_emitter.h"
#include "hbird/scenario/scenario_reader.h"
#include "hbird/scenario/scenario_schema.h"
#include "hbird/scenario/shipped_files.h"
#include "hbird/scenario/stand_preset.h"
#include "hbird/scenario/yaml_scalars.h"

namespace hbird {
namespace {

constexpr double kMultipleRelativeTolerance = 1e-9;
// Linux's NAME_MAX and a margin below PATH_MAX for the files inside.
constexpr std::size_t kMaxFileNameBytes = 255;
constexpr std::size_t kMaxOutputPathBytes = 3072;
// ".prev-YYYYmmddTHHMMSSZ-kk" (output/previous_results.cc) must still fit.
constexpr std::size_t kMaxDirectoryNameBytes = kMaxFileNameBytes - 32;

// Splits "law.settings.beta: expected ..." into its path and the rest.
std::pair<std::string, std::string> SplitConfigMessage(
    const std::string& message) {
  const std::size_t colon = message.find(": ");
  if (colon == std::string::npos || colon == 0 ||
      message.compare(0, 4, "law.") != 0 || message.find(' ') < colon) {
    return {"law.settings", message};
  }
  return {message.substr(0, colon), message.substr(colon + 2)};
}

}  // namespace

// The name becomes a directory (runs/<name>).
void CheckScenarioName(Scenario* scenario, const Checker& checker) {
  const std::string& name = scenario->name;
  if (name.empty() || name == "." || name == ".." ||
      name.find_first_of("/\\") != std::string::npos ||
      std::any_of(name.begin(), name.end(), [](char c) {
        return static_cast<unsigned char>(c) < 0x20;
      })) {
    checker.Fail(checker.Ref("name"),
                 fmt::format("expected a name usable as a directory name (no "
                             "'/'), got '{}'",
                             OneLine(name)));
  }
}

// The input is held over whole physics steps, so Ts must be k * dt.
void CheckTiming(Scenario* scenario, const Checker& checker) {
  const TimingSettings& timing = scenario->timing;
  const double timestep_s = scenario->plant.timestep_s;
  const NodeRef section = checker.Ref("timing");
  const NodeRef period = checker.Ref("timing.sample_period_s");
  const NodeRef length = checker.Ref("timing.trial_length_s");
  const double steps = std::round(timing.sample_period_s / timestep_s);
  if (steps < 1 || std::abs(timing.sample_period_s - steps * timestep_s) >
                       kMultipleRelativeTolerance * timing.sample_period_s) {
    const NodeRef timestep = checker.Ref("plant.timestep_s");
    const NodeRef& where = period.present ? period : timestep;
    checker.context().Fail(
        where.present ? where.node : section.node, period.path,
        fmt::format("expected an integer multiple of plant.timestep_s = {}, "
                    "got {} ({} steps)",
                    timestep_s, timing.sample_period_s,
                    timing.sample_period_s / timestep_s),
        section.key);
  }
  if (timing.trial_length_s < timing.sample_period_s) {
    const NodeRef& where = length.present ? length : period;
    checker.context().Fail(
        where.present ? where.node : section.node, length.path,
        fmt::format("expected a number >= timing.sample_period_s = {}, got {}",
                    timing.sample_period_s, timing.trial_length_s),
        section.key);
  }
}

// Instants and windows against the timing (the relative degrees, which
// decide the earliest instant each channel reaches, are checked when G is
// built: LiftedTrackingWeight).
void CheckTrackingTimes(Scenario* scenario, const Checker& checker) {
  const std::optional<TrackingProblem> problem =
      CheckTracking(scenario->tracking, scenario->timing.sample_period_s,
                    scenario->timing.trial_length_s);
  if (!problem) return;
  // The key if it was written, else the nearest enclosing one that was.
  std::string path = "tracking." + problem->key;
  NodeRef ref = checker.Ref(path);
  for (std::string at = path; !ref.present;) {
    const std::size_t cut = at.find_last_of(".[");
    if (cut == std::string::npos) break;
    at = at.substr(0, cut);
    ref = checker.Ref(at);
  }
  checker.context().Fail(ref.present ? ref.node : checker.Ref("tracking").node,
                         path, problem->message, ref.key);
}

void CheckLawName(LawSettings* law, const Checker& checker) {
  if (const LawInfo* info = checker.registry().Find(law->name)) {
    law->name = info->name;  // an alias (the paper's G-ILC) written canonical
    return;
  }
  std::vector<std::string> names;
  for (const LawInfo& known : checker.registry().laws()) {
    names.push_back(known.name);
  }
  const NodeRef name = checker.Ref("law.name");
  checker.Fail(
      name.present ? name : checker.Ref("law"),
      names.empty()
          ? fmt::format("unknown law '{}' (no laws are registered)",
                        OneLine(law->name))
          : fmt::format("unknown law '{}' (did you mean '{}'? see `hbird "
                        "laws`)",
                        OneLine(law->name), NearestKey(law->name, names)));
}

namespace {

// A choice setting's word as its index; the old number (the index itself)
// is accepted with a note. A word for a setting that takes numbers fails.
void ResolveChoiceWords(LawSettings* law, const Checker& checker) {
  const LawInfo& info = *checker.registry().Find(law->name);
  for (auto& setting : law->settings) {
    // Not a structured binding: clang 14 (the fuzz and sanitizer trees)
    // cannot capture one in a lambda.
    const std::string& key = setting.first;
    std::vector<double>& values = setting.second;
    const NodeRef entry = checker.Ref(JoinPath("law.settings", key));
    const auto spec =
        std::find_if(info.settings.begin(), info.settings.end(),
                     [&key](const SettingSpec& s) { return s.key == key; });
    const bool word = values.size() == 1 && std::isnan(values[0]) &&
                      entry.present && entry.node.IsScalar();
    if (spec == info.settings.end()) continue;  // LawConfig names the nearest
    if (spec->choices.empty()) {
      if (word) {
        checker.Fail(entry, "expected a number or a list of numbers, got " +
                                Describe(entry.node));
      }
      continue;
    }
    const std::vector<std::string>& choices = spec->choices;
    if (word) {
      const auto found =
          std::find(choices.begin(), choices.end(), entry.node.Scalar());
      if (found == choices.end()) {
        checker.Fail(entry,
                     fmt::format("expected one of {}, got {} (did you "
                                 "mean '{}'?)",
                                 JoinNames(choices), Describe(entry.node),
                                 NearestKey(entry.node.Scalar(), choices)));
      }
      values = {static_cast<double>(found - choices.begin())};
    } else if (values.size() == 1 && values[0] >= 0 &&
               values[0] < static_cast<double>(choices.size()) &&
               values[0] == std::floor(values[0])) {
      checker.Note(fmt::format(
          "law.settings.{}: {} is the old spelling of '{}' (write the word)",
          key, NumberText(values[0]),
          choices[static_cast<std::size_t>(values[0])]));
    }
  }
  for (const SettingSpec& spec : info.settings) {
    if (!spec.choices.empty()) law->choices[spec.key] = spec.choices;
  }
}

}  // namespace

void CheckLawSettings(LawSettings* law, const Checker& checker) {
  const NodeRef section = checker.Ref("law");
  const NodeRef settings = checker.Ref("law.settings");
  const int num_channels = static_cast<int>(kChannelNames.size());
  ResolveChoiceWords(law, checker);
  try {
    // Create, not just LawConfig: a law may check settings in combination.
    checker.registry().Create(law->name, law->settings, num_channels);
  } catch (const std::exception& error) {
    auto [path, rest] = SplitConfigMessage(error.what());
    std::string key =
        path.size() > settings.path.size() + 1 && IsUnder(path, settings.path)
            ? path.substr(settings.path.size() + 1)
            : "";
    key = key.substr(0, key.find('['));
    const NodeRef entry = checker.Ref(JoinPath(settings.path, key));
    const YAML::Node where = !key.empty() && entry.present ? entry.key
                             : settings.present            ? settings.node
                                                           : section.node;
    checker.context().Fail(where, path, rest, settings.key);
  }
  // Resolved: every setting explicit, defaults included. (An empty default
  // is derived from the model at Reset: left out.)
  for (const SettingSpec& spec : checker.registry().Find(law->name)->settings) {
    if (!spec.default_value.empty()) {
      law->settings.emplace(spec.key, spec.default_value);
    }
  }
}

void CheckRenderLayout(RenderSettings* render, const Checker& checker) {
  if (render->layout == RenderLayout::kSideBySide &&
      render->trials.size() != 2) {
    const NodeRef list = checker.Ref("render.trials");
    checker.Fail(
        list.present ? list : checker.Ref("render.layout"),
        fmt::format("expected 2 trials for layout side-by-side, got {}",
                    render->trials.size()));
  }
}

void DefaultOutputDirectory(Scenario* scenario, const Checker& checker) {
  const NodeRef directory = checker.Ref("output.directory");
  if (!directory.present) {
    scenario->output.directory =
        (std::filesystem::path("runs") / scenario->name).string();
  }
  // Refused here rather than by mkdir after the model is compiled: every
  // part a name the file system takes (NAME_MAX), the last one with room
  // for the ".prev-<UTC time>-k" an earlier run's results move to.
  const std::string& path = scenario->output.directory;
  const NodeRef& where = directory.present ? directory : checker.Ref("name");
  if (path.size() > kMaxOutputPathBytes) {
    checker.Fail(where, fmt::format("expected an output directory path of at "
                                    "most {} bytes, got {} bytes",
                                    kMaxOutputPathBytes, path.size()));
  }
  const std::filesystem::path parts(path);
  for (auto part = parts.begin(); part != parts.end(); ++part) {
    const bool last = std::next(part) == parts.end();
    const std::size_t most = last ? kMaxDirectoryNameBytes : kMaxFileNameBytes;
    if (part->string().size() > most) {
      checker.Fail(where,
                   fmt::format("expected an output directory whose {} has at "
                               "most {} bytes{}, got {} bytes ('{:.40}...')",
                               last ? "last part" : "every part", most,
                               last ? " (room for its .prev- copy)" : "",
                               part->string().size(), OneLine(part->string())));
    }
  }
}

// Checked last: a missing file is about the machine, and every mistake in
// the scenario itself should be reported first.
void CheckModelFileExists(Scenario* scenario, const Checker& checker) {
  const std::string& path = scenario->plant.model_file;
  const NodeRef ref = checker.Ref("plant.model_file");
  std::error_code error;
  const std::filesystem::file_status status =
      std::filesystem::status(path, error);
  if (std::filesystem::exists(status) &&
      !std::filesystem::is_regular_file(status)) {
    checker.Fail(ref, "expected a regular file (an MJCF model), got " +
                          std::string(std::filesystem::is_directory(status)
                                          ? "a directory: "
                                          : "a special file: ") +
                          path);
  }
  if (!std::filesystem::is_regular_file(status)) {
    if (ref.present) checker.Fail(ref, "model file not found: " + path);
    std::string searched;
    for (const std::filesystem::path& directory :
         ModelSearchDirectories(checker.scenario_dir())) {
      searched += ", " + directory.lexically_normal().string();
    }
    checker.Fail(ref, std::string("the stand model ") + kStandModelName +
                          " is not next to the scenario nor in hbird's model "
                          "directories (" +
                          searched.substr(2) + "); set plant.model_file");
  }
}

// Without the stabiliser each axis is a free double integrator: a gust
// pushes it away for good and the law has to learn the recovery as well.
// Not an error (the open stand is a legitimate study), but rarely meant.
void NoteOpenStandUnderDisturbance(Scenario* scenario, const Checker& checker) {
  if (scenario->feedback.enabled || scenario->disturbances.empty()) return;
  checker.Note(
      "feedback.enabled is false: the law flies the open stand (a free "
      "double integrator per axis), which the disturbances push away for "
      "good; the paper scenarios learn on a PD-stabilised stand "
      "(feedback: {enabled: true, kp_nm_per_rad, kd_nms_per_rad}, e.g. "
      "scenarios/paper_gilc_gust.yaml)");
}

// The preset is read first; the keys after it overwrite what it set only
// where the file gives them.
void ApplyStandPreset(StandSettings* stand, const Checker&) {
  ApplyStandPresetToStand(stand);
}

void ApplyStandPresetElsewhere(Scenario* scenario, const Checker&) {
  ApplyStandPresetToScenario(scenario);
}

}  // namespace hbird

namespace hbird {

void CheckUncertainty(UncertaintySettings* u, const Checker& checker) {
  const std::pair<const char*, const std::vector<double>*> intervals[] = {
      {"inertia_scale_roll", &u->inertia_scale_roll},
      {"inertia_scale_pitch", &u->inertia_scale_pitch},
      {"inertia_scale_yaw", &u->inertia_scale_yaw},
      {"inertia_scale_roll_pitch", &u->inertia_scale_roll_pitch},
      {"mass_scale", &u->mass_scale},
      {"motor_time_constant_s", &u->motor_time_constant_s},
      {"com_offset_x_m", &u->com_offset_x_m},
      {"com_offset_y_m", &u->com_offset_y_m},
      {"com_offset_z_m", &u->com_offset_z_m}};
  long long grid = 1;
  for (const auto& [key, values] : intervals) {
    if (values->empty()) continue;
    const NodeRef ref = checker.Ref(JoinPath("uncertainty", key));
    if (values->size() != 2) {
      checker.Fail(ref, fmt::format("expected an interval [low, high] (or [] "
                                    "for perturbation's value), got {} numbers",
                                    values->size()));
    }
    if ((*values)[0] > (*values)[1]) {
      checker.Fail(ref, fmt::format("expected low <= high, got [{}, {}]",
                                    (*values)[0], (*values)[1]));
    }
    grid *= (*values)[0] == (*values)[1] ? 1 : u->points;
    if (grid > kMaxUncertaintyGridPoints) {
      checker.Fail(checker.Ref("uncertainty.points"),
                   fmt::format("expected at most {} grid points in all "
                               "(points ^ uncertain keys), got more with "
                               "points = {}: lower uncertainty.points",
                               kMaxUncertaintyGridPoints, u->points));
    }
  }
  const bool together = !u->inertia_scale_roll_pitch.empty();
  if (together &&
      (!u->inertia_scale_roll.empty() || !u->inertia_scale_pitch.empty())) {
    checker.Fail(
        checker.Ref("uncertainty.inertia_scale_roll_pitch"),
        "expected either inertia_scale_roll_pitch or inertia_scale_roll / "
        "inertia_scale_pitch, got both");
  }
}

}  // namespace hbird
