#include "hbird/fit/fit_tasks.h"

#include <fmt/format.h>

#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "hbird/base/atomic_file.h"
#include "hbird/base/sha256.h"
#include "hbird/base/text_file.h"

namespace hbird {
namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

constexpr int kTaskFileVersion = 1;
constexpr std::size_t kMaxTaskFileBytes = std::size_t{64} << 20;

const char* KindName(FitTask::Kind kind) {
  return kind == FitTask::Kind::kStart ? "start" : "replica";
}

int CountOf(const FitSpec& spec, FitTask::Kind kind) {
  return kind == FitTask::Kind::kStart ? spec.starts : spec.bootstrap_replicas;
}

// Exact: a hexadecimal float (inf and nan as words), read back by strtod.
std::string Exact(double value) { return fmt::format("{:a}", value); }

std::vector<std::string> Exact(const std::vector<double>& values) {
  std::vector<std::string> out;
  for (const double v : values) out.push_back(Exact(v));
  return out;
}

// Reading: any malformed field is one FitTaskError naming the file.
class TaskReader {
 public:
  explicit TaskReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void Fail(const std::string& what) const {
    throw FitTaskError(fmt::format("'{}': {}", path_, what));
  }
  const Json& Field(const Json& object, const char* key) const {
    if (!object.is_object() || !object.contains(key)) {
      Fail(fmt::format("missing key '{}'", key));
    }
    return object[key];
  }
  double Number(const Json& object, const char* key) const {
    return Parse(Field(object, key), key);
  }
  double Parse(const Json& text, const char* key) const {
    if (!text.is_string())
      Fail(fmt::format("key '{}': expected a number", key));
    const std::string& s = text.get_ref<const std::string&>();
    char* end = nullptr;
    const double value = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size()) {
      Fail(fmt::format("key '{}': expected a number, got '{}'", key, s));
    }
    return value;
  }
  std::vector<double> Numbers(const Json& object, const char* key) const {
    const Json& list = Field(object, key);
    if (!list.is_array()) Fail(fmt::format("key '{}': expected a list", key));
    std::vector<double> out;
    for (const Json& v : list) out.push_back(Parse(v, key));
    return out;
  }
  template <typename T>
  T Get(const Json& object, const char* key) const {
    try {
      return Field(object, key).get<T>();
    } catch (const Json::exception&) {
      Fail(fmt::format("key '{}': wrong type", key));
    }
  }

 private:
  std::string path_;
};

Json OutcomeJson(const OptimisationOutcome& o) {
  Json residuals = Json::array();
  for (const TrialResidual& r : o.best.residuals) {
    residuals.push_back({{"trial", r.trial},
                         {"measured_ratio", Exact(r.measured_ratio)},
                         {"simulated_ratio", Exact(r.simulated_ratio)},
                         {"log_residual", Exact(r.log_residual)},
                         {"held_out", r.held_out}});
  }
  return {{"start_values", Exact(o.start_values)},
          {"values", Exact(o.values)},
          {"evaluations", o.evaluations},
          {"first_objective", Exact(o.first_objective)},
          {"stop_reason", o.stop_reason},
          {"best",
           {{"simulated_2norm_rad", Exact(o.best.simulated_2norm_rad)},
            {"residuals", residuals},
            {"objective", Exact(o.best.objective)},
            {"failure", o.best.failure}}}};
}

OptimisationOutcome OutcomeOf(const TaskReader& read, const Json& j,
                              std::size_t parameters) {
  OptimisationOutcome o;
  o.start_values = read.Numbers(j, "start_values");
  o.values = read.Numbers(j, "values");
  if (o.values.size() != parameters || o.start_values.size() != parameters) {
    read.Fail(fmt::format("expected {} parameter values", parameters));
  }
  o.evaluations = read.Get<int>(j, "evaluations");
  o.first_objective = read.Number(j, "first_objective");
  o.stop_reason = read.Get<std::string>(j, "stop_reason");
  const Json& best = read.Field(j, "best");
  o.best.simulated_2norm_rad = read.Numbers(best, "simulated_2norm_rad");
  const Json& residuals = read.Field(best, "residuals");
  if (!residuals.is_array()) read.Fail("key 'residuals': expected a list");
  for (const Json& r : residuals) {
    TrialResidual residual;
    residual.trial = read.Get<int>(r, "trial");
    residual.measured_ratio = read.Number(r, "measured_ratio");
    residual.simulated_ratio = read.Number(r, "simulated_ratio");
    residual.log_residual = read.Number(r, "log_residual");
    residual.held_out = read.Get<bool>(r, "held_out");
    o.best.residuals.push_back(residual);
  }
  o.best.objective = read.Number(best, "objective");
  o.best.failure = read.Get<std::string>(best, "failure");
  return o;
}

}  // namespace

FitTask ParseFitTask(std::string_view text, const FitSpec& spec) {
  FitTask task;
  const std::size_t colon = text.find(':');
  const std::string_view kind = text.substr(0, colon);
  const std::string_view number = colon == std::string_view::npos
                                      ? std::string_view{}
                                      : text.substr(colon + 1);
  const auto parsed = std::from_chars(
      number.data(), number.data() + number.size(), task.number);
  const bool known = kind == "start" || kind == "replica";
  if (known) {
    task.kind =
        kind == "start" ? FitTask::Kind::kStart : FitTask::Kind::kReplica;
  }
  const int count = known ? CountOf(spec, task.kind) : 0;
  if (!known || number.empty() || parsed.ec != std::errc{} ||
      parsed.ptr != number.data() + number.size() || task.number < 1 ||
      task.number > count) {
    throw FitTaskError(fmt::format(
        "--task: expected start:I (I in 1..{}) or replica:I (I in 1..{}), "
        "got '{}'",
        spec.starts, spec.bootstrap_replicas, text));
  }
  return task;
}

std::string FitTaskPath(const std::string& directory, const FitTask& task) {
  return (fs::path(directory) / "fit_tasks" /
          fmt::format("{}_{:03}.json", KindName(task.kind), task.number))
      .string();
}

std::string FitFingerprint(const FitSpec& spec) {
  Json what = {{"text", spec.text},
               {"overrides", spec.overrides},
               {"holdout_trials", spec.target.holdout_trials},
               {"allow_underdetermined", spec.allow_underdetermined}};
  return Sha256Hex(what.dump());
}

void WriteFitTaskFile(const std::string& directory, const FitSpec& spec,
                      const FitTask& task, const OptimisationOutcome& outcome) {
  const fs::path path = FitTaskPath(directory, task);
  std::error_code error;
  fs::create_directories(path.parent_path(), error);
  if (error) {
    throw OutputError(fmt::format("cannot create '{}': {}",
                                  path.parent_path().string(),
                                  error.message()));
  }
  const Json out = {{"hbird_fit_task", kTaskFileVersion},
                    {"fit", FitFingerprint(spec)},
                    {"kind", KindName(task.kind)},
                    {"number", task.number},
                    {"outcome", OutcomeJson(outcome)}};
  WriteFileAtomically(path.string(), out.dump(1) + "\n");
}

std::vector<OptimisationOutcome> ReadFitTaskFiles(const std::string& directory,
                                                  const FitSpec& spec,
                                                  FitTask::Kind kind) {
  std::vector<OptimisationOutcome> outcomes;
  const std::string fingerprint = FitFingerprint(spec);
  for (int number = 1; number <= CountOf(spec, kind); ++number) {
    const FitTask task{kind, number};
    const std::string path = FitTaskPath(directory, task);
    const TaskReader read(path);
    if (!fs::exists(path)) {
      read.Fail(fmt::format("missing: run --task {}:{} first", KindName(kind),
                            number));
    }
    Json j;
    try {
      j = Json::parse(ReadTextFile(path, kMaxTaskFileBytes, "fit task file"));
    } catch (const Json::exception&) {
      read.Fail("not a fit task file (not JSON)");
    }
    if (read.Get<int>(j, "hbird_fit_task") != kTaskFileVersion) {
      read.Fail(
          fmt::format("expected a version {} fit task file", kTaskFileVersion));
    }
    if (read.Get<std::string>(j, "fit") != fingerprint ||
        read.Get<std::string>(j, "kind") != KindName(kind) ||
        read.Get<int>(j, "number") != number) {
      read.Fail(fmt::format(
          "written by another fit (a different file, --set, "
          "--holdout-trials or --allow-underdetermined): run --task {}:{} "
          "again",
          KindName(kind), number));
    }
    outcomes.push_back(
        OutcomeOf(read, read.Field(j, "outcome"), spec.parameters.size()));
  }
  return outcomes;
}

}  // namespace hbird
