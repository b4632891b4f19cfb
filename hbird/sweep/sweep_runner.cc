#include "hbird/sweep/sweep_runner.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <ostream>
#include <set>
#include <sstream>
#include <thread>

#include "hbird/base/atomic_file.h"
#include "hbird/base/csv_cell.h"
#include "hbird/base/directory_lock.h"
#include "hbird/base/interrupt_watch.h"
#include "hbird/base/json_number.h"
#include "hbird/base/progress_bar.h"
#include "hbird/base/sha256.h"
#include "hbird/base/text_file.h"
#include "hbird/ilc/lifted_model.h"
#include "hbird/ilc/markov_identification.h"
#include "hbird/ilc/robust_monotone.h"
#include "hbird/ilc/task_lifted_model.h"
#include "hbird/laws/law_registry.h"
#include "hbird/laws/predicted_convergence.h"
#include "hbird/output/previous_results.h"
#include "hbird/plant/controller_model.h"
#include "hbird/plant/plant.h"
#include "hbird/plant/plant_linearisation.h"
#include "hbird/plots/robustness_plot.h"
#include "hbird/scenario/identified_model_file.h"
#include "hbird/report/sweep_columns.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/sweep/case_files.h"
#include "hbird/trial/campaign.h"
#include "hbird/trial/lift_rows.h"
#include "hbird/trial/tracking_task.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

// The law as a fixed linear map on the nominal model, as far as the law
// declares one (PlanLinearPrediction): a law whose gain varies per trial
// (gradient-optimal) is held at the gain of its first update from e_1; a
// law of another form is not predicted.
LinearPrediction PredictionLaw(const LawRegistry& registry,
                               const Scenario& scenario,
                               const LiftedModel& nominal,
                               const Eigen::VectorXd& first_error) {
  auto law = registry.Create(scenario.law.name, scenario.law.settings, 3);
  law->Reset(nominal);
  return PlanLinearPrediction(std::move(law), scenario.law.name, nominal,
                              first_error);
}

// What the prediction's law is reset with: G, or for a law that honours
// input limits G with the box +-authority, the torque authority about hover
// of the nominal plant (as the campaign's task, trial/tracking_task.h).
std::unique_ptr<TaskLiftedModel> LimitsTask(const LawRegistry& registry,
                                            const Scenario& scenario,
                                            const Plant& nominal,
                                            const LiftedModel& g) {
  if (!LawUsesInputLimits(registry, scenario.law.name)) return nullptr;
  const Eigen::Vector3d upper = nominal.TorqueAuthority();
  return std::make_unique<TaskLiftedModel>(g, Eigen::VectorXd(), -upper, upper);
}

Json Predict(const LawRegistry& registry, const Scenario& scenario,
             const std::vector<int>& degrees, const TrialRecord* first_trial,
             int num_samples, int max_dense_size) {
  const double ts = scenario.timing.sample_period_s;
  const Plant nominal = Plant::Load(scenario.plant);
  // The controller's G as the campaign builds it: an identified model's
  // Markov blocks, or the nominal plant's state space.
  std::unique_ptr<LiftedModel> controller;
  if (scenario.controller_model.source == ModelSource::kIdentified) {
    controller = std::make_unique<DenseLiftedModel>(
        ToeplitzFromBlocks(scenario.controller_model.identified->blocks,
                           num_samples),
        3, 3, degrees);
  } else {
    controller = std::make_unique<StateSpaceLiftedModel>(
        BuildControllerModel(scenario, nominal), num_samples, degrees);
  }
  const LiftedModel& g = *controller;
  // The true G: the perturbed plant linearised, lifted with the nominal
  // relative degrees (that is how the campaign lifts its errors).
  const Plant truth = Plant::Perturbed(nominal, scenario.perturbation);
  const StateSpaceLiftedModel g_true_undelayed(
      LinearisePlant(truth, scenario.feedback, ts), num_samples, degrees);
  const DelayedLiftedModel g_true(g_true_undelayed,
                                  scenario.perturbation.input_delay_samples);

  const int rows =
      first_trial ? static_cast<int>(first_trial->output_rad.rows()) : 0;
  Eigen::VectorXd e1;
  bool from_measurement = false;
  if (first_trial != nullptr && !first_trial->diverged && rows >= num_samples) {
    e1 = LiftRows(first_trial->reference_rad, degrees, num_samples) -
         LiftRows(first_trial->output_rad, degrees, num_samples);
    from_measurement = true;
  } else if (first_trial != nullptr) {
    // Trial 1 (u = 0) already diverged: predict from e_1 = r.
    e1 = LiftRows(first_trial->reference_rad, degrees, num_samples);
  } else {
    return Json{{"error", "no first trial"}};
  }
  const std::unique_ptr<TaskLiftedModel> limits =
      LimitsTask(registry, scenario, nominal, g);
  const LinearPrediction plan =
      PredictionLaw(registry, scenario,
                    limits ? *limits : static_cast<const LiftedModel&>(g), e1);
  if (plan.law == nullptr) {
    return Json{{"skipped", plan.skipped}, {"e1_measured", from_measurement}};
  }
  const double beta_1 = plan.first_gain;
  const bool fixed_map = !plan.frozen;
  const bool with_spectrum = g.output_size() <= max_dense_size;
  const ContractionPrediction p =
      PredictContraction(*plan.law, g_true, e1, scenario.trials, with_spectrum);
  Json out = {{"final_ratio", JsonNumber<Json>(p.final_ratio)},
              {"rate", JsonNumber<Json>(p.rate)},
              {"monotone", p.monotone},
              {"spectral_radius", JsonNumber<Json>(p.spectral_radius)},
              {"norm_2", JsonNumber<Json>(p.norm_2)},
              {"fixed_map", fixed_map},
              {"e1_measured", from_measurement}};
  if (std::isfinite(beta_1)) out["beta_1"] = beta_1;
  // The certificate (docs/robustness.md): only a law that is one fixed map
  // u + L e has one, ||I - G_true L||_2 < 1 on this case's linearised plant;
  // null when the law has none or E was not formed (max_dense_size).
  out["certified_monotone"] = fixed_map && std::isfinite(p.norm_2)
                                  ? Json(CertifiedMonotone(p.norm_2))
                                  : Json();
  return out;
}

std::string ScenarioKey(const Scenario& scenario) {
  return Sha256Hex(EmitResolved(scenario, /*include_output_directory=*/false));
}

// The case number and the swept labels as cells (sweep_columns.h).
std::string Csv(const Json& value) {
  return SweepCsvCell(value, SweepValue::kNumber);
}

// "Never reached": null in the case files (-1 in those written before).
Json TrialsTo(int trials) { return trials < 0 ? Json() : Json(trials); }

}  // namespace

Json RunSweepCase(const SweepSpec& spec, const SweepCase& sweep_case,
                  const Scenario& scenario, const LawRegistry& registry) {
  Json parameters = Json::array();
  for (const CaseParameter& p : sweep_case.parameters) {
    parameters.push_back(
        {{"key", p.key},
         {"label", p.label},
         {"value", p.value ? JsonNumber<Json>(*p.value) : Json()}});
  }
  Json out = {
      {"sweep_id", spec.id},
      {"sweep_name", spec.name},
      {"mode", spec.mode == SweepSpec::Mode::kGrid ? "grid" : "monte_carlo"},
      {"keys", spec.keys},
      {"total_cases", spec.cases.size()},
      {"case", sweep_case.index},
      {"parameters", parameters},
      {"overrides", sweep_case.overrides},
      {"scenario_sha256", ScenarioKey(scenario)},
      {"law", scenario.law.name},
      {"trials", scenario.trials},
      {"error", ""}};
  try {
    std::optional<TrialRecord> first;
    const TrialObserver keep_first = [&first](const TrialRecord& record,
                                              const TrialMetrics&) {
      if (record.trial == 1) first = record;
    };
    const CampaignResult result = RunCampaign(scenario, registry, keep_first);
    Eigen::VectorXd norms(static_cast<Eigen::Index>(result.trials.size()));
    Json norms_json = Json::array();
    for (std::size_t k = 0; k < result.trials.size(); ++k) {
      const auto& e = result.trials[k].error_2norm;
      norms[k] = result.trials[k].diverged
                     ? std::nan("")
                     : std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
      norms_json.push_back(JsonNumber<Json>(norms[k]));
    }
    // A diverged campaign stops early: its final ratio is no number.
    const MeasuredContraction m = MeasureContraction(norms);
    const bool complete =
        static_cast<int>(result.trials.size()) == scenario.trials;
    const double final_ratio = complete ? m.final_ratio : std::nan("");
    out["error_2norm"] = norms_json;
    // With `tracking:`, error_2norm is the weighted norm the law learns;
    // the unweighted one over the whole trial is kept beside it.
    double full_final_ratio = std::nan("");
    if (scenario.tracking.Active()) {
      Json full_json = Json::array();
      for (const TrialMetrics& trial : result.trials) {
        const auto& f = trial.full_error_2norm;
        full_json.push_back(JsonNumber<Json>(
            trial.diverged
                ? std::nan("")
                : std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2])));
      }
      if (complete && full_json.size() > 0 && full_json.front().is_number() &&
          full_json.back().is_number()) {
        full_final_ratio =
            full_json.back().get<double>() / full_json.front().get<double>();
      }
      out["full_error_2norm"] = full_json;
    }
    out["measured"] = {
        {"diverged", result.diverged},
        {"divergence", result.divergence_message},
        {"final_ratio", JsonNumber<Json>(final_ratio)},
        {"rate", JsonNumber<Json>(complete ? m.rate : std::nan(""))},
        {"last_ratio",
         JsonNumber<Json>(complete ? m.last_ratio : std::nan(""))},
        {"monotone", m.monotone && !result.diverged},
        {"trials_to_10_percent", TrialsTo(m.trials_to_10_percent)},
        {"trials_to_1_percent", TrialsTo(m.trials_to_1_percent)}};
    if (scenario.tracking.Active()) {
      out["measured"]["full_final_ratio"] = JsonNumber<Json>(full_final_ratio);
    }
    const int num_samples = static_cast<int>(std::lround(
        scenario.timing.trial_length_s / scenario.timing.sample_period_s));
    out["predicted"] =
        Predict(registry, scenario, result.relative_degrees,
                first ? &*first : nullptr, num_samples, spec.max_dense_size);
    // Converging = finished all trials with ||e_K|| < ||e_1||. Without a
    // prediction there is nothing to agree with: no "agree".
    if (!out["predicted"].contains("skipped")) {
      const bool measured_converges = !result.diverged && final_ratio < 1.0;
      const Json& predicted_ratio = out["predicted"]["final_ratio"];
      const bool predicted_converges =
          predicted_ratio.is_number() && predicted_ratio.get<double>() < 1.0;
      out["agree"] = measured_converges == predicted_converges;
    }
  } catch (const std::exception& error) {
    out["error"] = error.what();
  }
  return out;
}

std::string SweepTableCsv(const Json& table) {
  const std::vector<std::string> keys =
      table["keys"].get<std::vector<std::string>>();
  const bool law_column = !SweepLawIsSwept(keys);
  std::string csv = "case";
  for (const std::string& key : keys) csv += "," + CsvText(key);
  if (law_column) csv += ",law_name";
  const std::vector<SweepColumn> columns = SweepColumnsOf(table["cases"]);
  for (const SweepColumn& column : columns) {
    csv += ",";
    csv += column.name;
  }
  csv += "\n";
  for (const Json& c : table["cases"]) {
    csv += Csv(c["case"]);
    for (const Json& p : c["parameters"]) csv += "," + Csv(p["label"]);
    if (law_column) csv += "," + Csv(c["law"]);
    for (const SweepColumn& column : columns) {
      csv += "," + SweepCsvCell(SweepCellValue(c, column), column.value);
    }
    csv += "\n";
  }
  return csv;
}

std::vector<std::string> WriteSweepTable(std::vector<Json> cases,
                                         const std::string& directory) {
  std::sort(cases.begin(), cases.end(), [](const Json& a, const Json& b) {
    return a["case"].get<int>() < b["case"].get<int>();
  });
  Json table = {
      {"sweep_id", cases.empty() ? "" : cases[0]["sweep_id"]},
      {"name", cases.empty() ? "" : cases[0]["sweep_name"]},
      {"mode", cases.empty() ? "" : cases[0]["mode"]},
      {"keys", cases.empty() ? Json::array() : cases[0]["keys"]},
      {"total_cases", cases.empty() ? 0 : cases[0]["total_cases"].get<int>()},
      {"cases", cases}};
  const fs::path dir(directory);
  WriteFileAtomically((dir / "sweep.json").string(), table.dump(1) + "\n");
  WriteFileAtomically((dir / "sweep.csv").string(), SweepTableCsv(table));
  std::vector<std::string> warnings;
  int skipped = 0;
  std::string reason;
  for (const Json& c : table["cases"]) {
    if (c.contains("predicted") && c["predicted"].contains("skipped")) {
      if (skipped++ == 0) reason = c["predicted"]["skipped"].get<std::string>();
    }
  }
  if (skipped > 0) {
    warnings.push_back(fmt::format("no predicted columns for {} case(s): {}",
                                   skipped, reason));
  }
  if (auto warning =
          WriteRobustnessPlot(table, (dir / "robustness.png").string())) {
    warnings.push_back(*warning);
  }
  return warnings;
}

SweepOutcome RunSweep(const SweepOptions& options, LawRegistry& registry,
                      std::ostream& err) {
  const SweepSpec spec =
      LoadSweepSpec(options.file, options.overrides, registry);
  SweepOutcome outcome;
  outcome.cases_total = static_cast<int>(spec.cases.size());
  outcome.directory = options.output_directory;
  if (outcome.directory.empty()) {
    outcome.directory =
        ParseScenario(spec.text, spec.file, registry, options.overrides)
            .output.directory +
        "_sweep";
  }
  // One writer per directory for the whole sweep and its report
  // (directory_lock.h); the outcome carries the lock to the caller.
  outcome.lock = std::make_shared<const DirectoryLock>(outcome.directory);
  const fs::path cases_dir = fs::path(outcome.directory) / "cases";

  // The shard's cases, their scenarios resolved up front (single-threaded).
  struct Pending {
    const SweepCase* sweep_case;
    Scenario scenario;
  };
  std::vector<Pending> pending;
  for (const SweepCase& c : spec.cases) {
    if (!options.shard.Contains(c.index)) continue;
    Scenario scenario = CaseScenario(spec, c, options.overrides, registry);
    if (options.resume) {
      const auto done = ReadCaseFile(cases_dir / CaseFileName(c.index));
      if (done && done->value("sweep_id", "") == spec.id &&
          done->value("scenario_sha256", "") == ScenarioKey(scenario) &&
          done->value("error", "x").empty()) {
        ++outcome.cases_skipped;
        continue;
      }
    }
    pending.push_back({&c, std::move(scenario)});
  }

  // A model that does not compile is bad input, found before any case
  // runs (each distinct model once).
  std::set<std::string> models;
  for (const Pending& job : pending) {
    if (models.insert(job.scenario.plant.model_file).second) {
      Plant::Load(job.scenario.plant);
    }
  }
  // Every case resolved: now an earlier sweep's results (without --resume,
  // they are not this one's) are moved aside, and cases/ made.
  if (!options.resume) {
    if (auto aside =
            MovePreviousResultsAside(outcome.directory, SweepResultNames())) {
      outcome.warnings.push_back(
          fmt::format("the previous results in {} were moved to {}",
                      outcome.directory, *aside));
    }
  }
  std::error_code error;
  fs::create_directories(cases_dir, error);
  if (error) {
    throw OutputError(fmt::format("cannot create '{}': {}", cases_dir.string(),
                                  error.message()));
  }

  const int hardware =
      static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int workers =
      std::max(1, std::min(options.workers > 0 ? options.workers : hardware,
                           static_cast<int>(pending.size())));
  if (!options.quiet) {
    err << fmt::format(
        "sweep {}: {} cases, shard {}/{}: {} to run, {} already done, "
        "{} workers\n",
        spec.name, spec.cases.size(), options.shard.index, options.shard.count,
        pending.size(), outcome.cases_skipped, workers);
  }
  for (const std::string& note : spec.notes) {
    err << "hbird: note: " << note << "\n";
  }
  const auto start = Clock::now();
  ProgressBar progress(err, static_cast<int>(pending.size()), "cases",
                       IsTerminal(err), ProgressBar::OffTerminal::kLinePerStep,
                       options.quiet);
  std::atomic<std::size_t> next{0};
  std::atomic<int> failed{0};
  std::mutex first_error_mutex;
  std::string first_output_error;
  const std::string resume_hint =
      options.resume_command.empty()
          ? std::string()
          : "; resume with: " + options.resume_command;
  // Before the workers start, so that only the watcher takes the signals.
  const InterruptWatch interrupt([&](int signal, bool second) {
    err << (second ? fmt::format("\nhbird: {} again: stopping now; the "
                                 "finished cases are kept{}\n",
                                 SignalName(signal), resume_hint)
                   : fmt::format("\nhbird: {}: no new case starts; waiting "
                                 "for the cases in progress (again to stop "
                                 "now)\n",
                                 SignalName(signal)))
        << std::flush;
  });
  {
    std::vector<std::jthread> pool;
    for (int w = 0; w < workers; ++w) {
      pool.emplace_back([&] {
        // Each case makes its own plants and mjData inside RunCampaign.
        for (std::size_t i = next++;
             i < pending.size() && !interrupt.interrupted(); i = next++) {
          const Pending& job = pending[i];
          const Json result =
              RunSweepCase(spec, *job.sweep_case, job.scenario, registry);
          const bool case_failed = !result["error"].get<std::string>().empty();
          if (case_failed) ++failed;
          try {
            WriteFileAtomically(
                (cases_dir / CaseFileName(job.sweep_case->index)).string(),
                result.dump(1) + "\n");
          } catch (const std::exception& e) {
            const std::lock_guard<std::mutex> lock(first_error_mutex);
            if (first_output_error.empty()) first_output_error = e.what();
          }
          progress.Advance(1, case_failed ? fmt::format("case {} failed",
                                                        job.sweep_case->index)
                                          : "");
        }
      });
    }
  }  // joins
  if (!first_output_error.empty()) {
    if (!resume_hint.empty()) {
      err << "hbird: note: the finished cases are kept" << resume_hint << "\n";
    }
    throw OutputError(first_output_error);
  }
  outcome.interrupted_by = interrupt.signal();
  outcome.cases_run =
      std::min(static_cast<int>(pending.size()), progress.done());
  outcome.cases_failed = failed;
  const double elapsed_s =
      std::chrono::duration<double>(Clock::now() - start).count();

  // The table: every case file of this sweep in the directory.
  std::vector<Json> cases;
  for (const SweepCase& c : spec.cases) {
    if (!options.shard.Contains(c.index)) continue;
    if (auto done = ReadCaseFile(cases_dir / CaseFileName(c.index));
        done && done->value("sweep_id", "") == spec.id) {
      cases.push_back(std::move(*done));
    }
  }
  for (std::string& warning :
       WriteSweepTable(std::move(cases), outcome.directory)) {
    outcome.warnings.push_back(std::move(warning));
  }
  const Json timing = {{"elapsed_s", elapsed_s},
                       {"workers", workers},
                       {"cases_run", outcome.cases_run},
                       {"cases_skipped", outcome.cases_skipped},
                       {"shard", fmt::format("{}/{}", options.shard.index,
                                             options.shard.count)}};
  WriteFileAtomically((fs::path(outcome.directory) / "timing.json").string(),
                      timing.dump(1) + "\n");
  return outcome;
}

}  // namespace hbird
