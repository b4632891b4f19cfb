#include "hbird/cli/commands.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>

#include "hbird/base/atomic_file.h"
#include "hbird/cli/command_errors.h"
#include "hbird/cli/command_set.h"
#include "hbird/cli/render_command.h"
#include "hbird/cli/report_command.h"
#include "hbird/cli/robust_command.h"
#include "hbird/fit/fit_spec.h"
#include "hbird/laws/law_config.h"
#include "hbird/laws/plugin_loader.h"
#include "hbird/output/run_session.h"
#include "hbird/plant/model_geometry.h"
#include "hbird/plant/plant.h"
#include "hbird/plots/plots.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/sweep/sweep_spec.h"
#include "hbird/trial/campaign_setup.h"
#include "hbird/trial/feasibility.h"

namespace hbird {
namespace {

std::string FormatValues(const std::vector<double>& values) {
  if (values.empty()) return "(model)";  // derived from the model at Reset
  if (values.size() == 1) return fmt::format("{}", values[0]);
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    out += fmt::format("{}{}", i == 0 ? "" : ", ", values[i]);
  }
  return out + "]";
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

void PrintLaws(const LawRegistry& registry, std::ostream& out) {
  for (const LawInfo& law : registry.laws()) {
    std::string aliases;
    for (const std::string& alias : law.aliases) {
      aliases += (aliases.empty() ? "" : ", ") + alias;
    }
    out << law.name << ": " << law.summary
        << (aliases.empty() ? "" : "  (also: " + aliases + ")")
        << (law.origin == "built-in" ? "" : "  [plugin " + law.origin + "]")
        << "\n";
    if (law.settings.empty()) out << "    (no settings)\n";
    for (const SettingSpec& spec : law.settings) {
      // A choice shows its default word and every word it takes.
      std::string default_text = FormatValues(spec.default_value);
      std::string words;
      for (std::size_t i = 0; i < spec.choices.size(); ++i) {
        words += (i ? " | " : "") + spec.choices[i];
        if (spec.default_value.size() == 1 &&
            spec.default_value[0] == static_cast<double>(i)) {
          default_text = spec.choices[i];
        }
      }
      out << fmt::format("    {:<20} default {:<10} {}{}{}\n", spec.key,
                         default_text, spec.description,
                         spec.per_channel ? " (per channel)" : "",
                         words.empty() ? "" : " (one of " + words + ")");
    }
  }
}

std::optional<LawRegistry> LoadRegistry(const std::vector<std::string>& plugins,
                                        PluginConsent consent,
                                        std::ostream& err) {
  LawRegistry registry = LawRegistry::Builtin();
  registry.set_consent(std::move(consent));
  for (const std::string& plugin : plugins) {
    try {
      LoadLawPlugin(plugin, registry);
    } catch (const std::exception& error) {
      err << kErrorPrefix << "--plugin " << error.what() << "\n";
      return std::nullopt;
    }
  }
  return registry;
}

namespace {

// The model compiled and flown as `run` would set it up (CheckCampaign),
// and the render camera looked up in it. Returns the run's warnings; throws
// on a bad model, camera or law.
std::vector<std::string> CheckRunnable(const Scenario& scenario,
                                       const LawRegistry& registry) {
  std::vector<std::string> warnings = CheckCampaign(scenario, registry);
  if (scenario.render.camera != "free") {
    const Plant plant = Plant::Load(scenario.plant);
    if (!plant.HasCamera(scenario.render.camera)) {
      throw ModelError(fmt::format(
          "{}: render.camera: no camera '{}' in the model {} (use a camera "
          "of the MJCF or free)",
          scenario.source_file, scenario.render.camera,
          scenario.plant.model_file));
    }
  }
  return warnings;
}

// Feasibility before trial 1 (trial/feasibility.h): its lines to `lines`
// (each prefixed), its warnings to `err`.
void ReportFeasibility(const Scenario& scenario, const LawRegistry& registry,
                       const FeasibilityOptions& options,
                       const std::string& prefix, std::ostream* lines,
                       std::ostream& err, const std::string& warn_prefix) {
  const CampaignSetup setup = PrepareCampaign(scenario);
  const Feasibility feasibility =
      CheckFeasibility(scenario, setup, registry, options);
  if (lines != nullptr) {
    for (const std::string& line : FeasibilityLines(feasibility)) {
      *lines << prefix << line << "\n";
    }
  }
  for (const std::string& warning : feasibility.warnings) {
    err << "hbird: warning: " << warn_prefix << warning << "\n";
  }
}

}  // namespace

void PrintNotes(const Scenario& scenario, std::ostream& err) {
  for (const std::string& note : scenario.notes.lines) {
    err << "hbird: note: " << note << "\n";
  }
}

int ValidateCommand(const ValidateOptions& options, LawRegistry& registry,
                    std::ostream& out, std::ostream& err) {
  const std::vector<std::string>& files = options.files;
  const std::vector<std::string>& overrides = options.overrides;
  const FeasibilityOptions& feasibility = options.feasibility;
  int exit_code = kExitOk;
  for (const std::string& file : files) {
    try {
      const Scenario scenario = LoadScenarioFile(file, registry, overrides);
      PrintNotes(scenario, err);
      // A sweep file: every case expanded and parsed (LoadSweepSpec).
      std::string cases;
      std::optional<SweepSpec> sweep;
      if (IsSweepFile(file)) {
        sweep = LoadSweepSpec(file, overrides, registry);
        cases = fmt::format(", sweep of {} cases", sweep->cases.size());
      }
      // A fit file: its section read and every range end parsed.
      if (IsFitFile(file)) {
        const FitSpec spec = LoadFitSpec(file, overrides, registry);
        cases = fmt::format(", fit of {} parameters to {} trials",
                            spec.parameters.size(), spec.target.trials.size());
      }
      const std::vector<std::string> warnings =
          CheckRunnable(scenario, registry);
      // Every case prepared as the sweep would prepare it (a case whose
      // values read fine can still fail there): its messages name the file.
      if (sweep) {
        for (const SweepCase& sweep_case : sweep->cases) {
          CheckCampaign(CaseScenario(*sweep, sweep_case, overrides, registry),
                        registry);
        }
      }
      out << fmt::format(
          "{}: ok (law {}, {} trials of {} s, sample period {} s, physics "
          "step {} s{})\n",
          file, scenario.law.name, scenario.trials,
          scenario.timing.trial_length_s, scenario.timing.sample_period_s,
          scenario.plant.timestep_s, cases);
      for (const std::string& warning : warnings) {
        err << "hbird: warning: " << file << ": " << warning << "\n";
      }
      ReportFeasibility(scenario, registry, feasibility, "  ", &out, err,
                        file + ": ");
      if (scenario.uncertainty.declared() &&
          scenario.controller_model.source == ModelSource::kIdentified) {
        out << "  robust: not certified: the controller model is identified "
               "from records (hbird robust certifies the analytic and "
               "linearised models; docs/identify.md)\n";
      } else if (scenario.uncertainty.declared()) {
        // The certified region (hbird robust), in brief.
        for (const std::string& line :
             RobustSummaryLines(ComputeRobustRegion(scenario, registry))) {
          out << "  robust: " << line << "\n";
        }
      }
    } catch (const std::exception& error) {
      err << kErrorPrefix << error.what() << "\n";
      exit_code = kExitBadInput;
    }
  }
  return exit_code;
}

int RunCommand(const RunOptions& options, LawRegistry& registry,
               std::ostream& out, std::ostream& err,
               const CampaignRunner& campaign) {
  Scenario scenario;
  const int loaded = RunReportingErrors(err, kExitBadInput, [&] {
    scenario =
        LoadScenarioFile(options.scenario_file, registry, options.overrides);
    PrintNotes(scenario, err);
    if (IsSweepFile(options.scenario_file)) {
      throw ScenarioError(fmt::format(
          "{}: sweep: this is a sweep file; run it with `hbird sweep {}` "
          "(hbird run would ignore its sweep section)",
          options.scenario_file, options.scenario_file));
    }
    if (IsFitFile(options.scenario_file)) {
      throw ScenarioError(fmt::format(
          "{}: fit: this is a fit file; run it with `hbird fit {}` (hbird run "
          "would ignore its fit section)",
          options.scenario_file, options.scenario_file));
    }
    return kExitOk;
  });
  if (loaded != kExitOk) return loaded;
  // Advisory: a model or law that cannot be prepared fails the campaign
  // itself next, with its own line and exit code (`validate` reports it).
  try {
    std::ostringstream lines, warnings;
    ReportFeasibility(scenario, registry, options.feasibility,
                      "hbird: feasibility: ", options.quiet ? nullptr : &lines,
                      warnings, "");
    err << lines.str() << warnings.str();
  } catch (const std::exception&) {
  }
  if (!options.output_directory.empty()) {
    scenario.output.directory = options.output_directory;
  }

  // One writer per directory, for the whole run and its plots
  // (output/run_session.h).
  std::optional<RunSession> session;
  const int locked = RunReportingErrors(err, kExitRuntimeFailure, [&] {
    session.emplace(scenario, registry.plugins());
    return kExitOk;
  });
  if (locked != kExitOk) return locked;
  // Said even with --quiet (which silences progress, not where results
  // went).
  session->OnPreviousResultsMoved(
      [&err](const std::string& directory, const std::string& moved_to) {
        err << "hbird: note: the previous results in " << directory
            << " were moved to " << moved_to << "\n";
      });
  CampaignResult result;
  bool any_diverged = false;
  const auto start = std::chrono::steady_clock::now();
  const int ran = RunReportingErrors(err, kExitRuntimeFailure, [&] {
    const TrialObserver observer = [&](const TrialRecord& record,
                                       const TrialMetrics& metrics) {
      session->AddTrial(record, metrics);
      any_diverged = any_diverged || metrics.diverged;
      if (options.quiet) return;
      std::string events;
      for (const std::string& name : metrics.events) {
        events += (events.empty() ? "  [" : ", ") + name;
      }
      if (!events.empty()) events += "]";
      err << fmt::format(
                 "trial {}/{}  error 2-norm roll {:.3e} pitch {:.3e} "
                 "yaw {:.3e} rad  ({:.2f} s, elapsed {:.1f} s){}{}",
                 metrics.trial, scenario.trials, metrics.error_2norm[0],
                 metrics.error_2norm[1], metrics.error_2norm[2],
                 metrics.elapsed_s, SecondsSince(start), events,
                 metrics.diverged ? "  DIVERGED" : "")
          << std::endl;  // flushed: progress must show while running
    };
    try {
      result = campaign(scenario, registry, observer);
    } catch (const std::exception& error) {
      session->Fail(error.what(), SecondsSince(start));
      throw;
    }
    session->Finish(result, SecondsSince(start));
    return kExitOk;
  });
  if (ran != kExitOk) {
    if (ran == kExitRuntimeFailure && session->started()) {
      out << "partial results: " << session->writer().summary_path() << "\n";
    }
    return ran;
  }
  const RunWriter& writer = session->writer();

  for (const std::string& warning : result.warnings) {
    err << "hbird: warning: " << warning << "\n";
  }
  try {
    session->WriteModelGeometry();
  } catch (const std::exception& error) {
    err << "hbird: warning: " << kModelGeometryFile
        << " not written, the report has no 3D replay: " << error.what()
        << "\n";
  }
  // From the files just written, as `hbird render` would read them.
  if (options.plots) WriteRunPlotsOrWarn(writer.directory(), err, &registry);
  // The lock is held through `after_run` (render, told it is held) and the
  // report, so no other writer gets in between them and the run.
  const int after_run_code =
      options.after_run ? options.after_run(writer.directory(), out, err)
                        : kExitOk;
  // Last, so the page shows the plots and videos just written.
  ReportOptions report_options{writer.directory(), options.mat, {}};
  report_options.directory_already_locked = true;
  const int report_code = WriteReportsAfterRun(report_options, err);
  // Absolute, so the path is right whichever directory the user is in.
  out << "results: "
      << std::filesystem::absolute(writer.summary_path())
             .lexically_normal()
             .string()
      << "\n";
  if (report_code == kExitOk) PrintReportPath(writer.directory(), out);
  if (result.diverged || any_diverged) {
    PrintError(err, result.divergence_message.empty()
                        ? std::string("a trial diverged")
                        : result.divergence_message);
    return kExitDiverged;
  }
  return after_run_code != kExitOk ? after_run_code : report_code;
}

namespace {

// --predict-by-update SECONDS, on validate and run alike.
void AddPredictByUpdateOption(CLI::App* command,
                              FeasibilityOptions* feasibility) {
  command
      ->add_option("--predict-by-update", feasibility->predict_by_update_s,
                   "Predict a law that is not u + L e (form other) by running "
                   "its own update on the controller's model, for at most "
                   "SECONDS of wall time")
      ->type_name("SECONDS")
      ->check(CLI::Range(0.0, 86400.0));
}

}  // namespace

void AddLawsCommand(CommandSet& commands) {
  CLI::App* command =
      commands.Add("laws", "List the learning laws and their settings",
                   [](CommandContext& context) {
                     PrintLaws(context.laws, context.out);
                     return static_cast<int>(kExitOk);
                   });
  commands.AddLawOptions(command);
}

void AddValidateCommand(CommandSet& commands) {
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* command =
      commands.Add("validate", "Check scenario files without running",
                   [options](CommandContext& context) {
                     return ValidateCommand(*options, context.laws, context.out,
                                            context.err);
                   });
  command->add_option("FILE", options->files, "Scenario YAML file(s)")
      ->required();
  CommandSet::AddSetOption(command, &options->overrides);
  commands.AddLawOptions(command);
  AddPredictByUpdateOption(command, &options->feasibility);
}

void AddRunCommand(CommandSet& commands) {
  struct Options {
    RunOptions run;
    bool render = false;
    bool no_plots = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = commands.Add(
      "run", "Run a scenario's campaign", [options](CommandContext& context) {
        RunOptions run = options->run;
        run.plots = !options->no_plots;
        if (options->render) {
          // After the campaign, from the files it wrote: one replay path
          // for `run --render` and `render`.
          LawRegistry* laws = &context.laws;
          run.after_run = [laws](const std::string& run_directory,
                                 std::ostream& out, std::ostream& err) {
            RenderOptions render;
            render.run_directory = run_directory;
            render.laws = laws;
            render.directory_already_locked = true;  // RunCommand holds it
            render.update_report = false;  // RunCommand writes it after
            return RenderCommand(render, out, err);
          };
        }
        return RunCommand(run, context.laws, context.out, context.err);
      });
  RunOptions& run = options->run;
  command->add_option("FILE", run.scenario_file, "Scenario YAML file")
      ->required();
  command->add_option("-o,--out", run.output_directory,
                      "Output directory (default: output.directory, "
                      "runs/<name>)");
  CommandSet::AddSetOption(command, &run.overrides);
  command->add_flag("--quiet,-q", run.quiet, "No per-trial progress");
  AddPredictByUpdateOption(command, &run.feasibility);
  commands.AddLawOptions(command);
  command->add_flag(
      "--render", options->render,
      "Also render videos of render.trials when the run is written");
  command->add_flag("--no-plots", options->no_plots,
                    "Skip the plots (convergence, tracking, error, input)");
  command->add_flag(
      "--mat", run.mat,
      "Also write run.mat (MATLAB/Octave) into the run directory");
}

}  // namespace hbird
