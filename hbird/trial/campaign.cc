#include "hbird/trial/campaign.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include "hbird/base/channels.h"
#include "hbird/disturbances/disturbance_set.h"
#include "hbird/disturbances/measurement_model.h"
#include "hbird/ilc/error_metrics.h"
#include "hbird/ilc/lifted_model.h"
#include "hbird/laws/law_registry.h"
#include "hbird/plant/controller_model.h"
#include "hbird/plant/plant.h"
#include "hbird/reference/reference.h"
#include "hbird/scenario/scenario_events.h"
#include "hbird/trial/campaign_setup.h"
#include "hbird/trial/lift_rows.h"
#include "hbird/trial/tracking_task.h"
#include "hbird/trial/trial_runner.h"

namespace hbird {
namespace {

TrialMetrics TrialMetricsOf(const TrialRecord& record,
                            const Eigen::VectorXd& error,
                            const Eigen::VectorXd& input,
                            const TaskLiftedModel* task) {
  TrialMetrics metrics;
  metrics.trial = record.trial;
  const Eigen::VectorXd two_norms = ChannelTwoNorms(error, kChannelCount);
  const Eigen::VectorXd rms = ChannelRms(error, kChannelCount);
  for (int c = 0; c < kChannelCount; ++c) {
    metrics.error_2norm[c] = two_norms[c];
    metrics.error_rms_rad[c] = rms[c];
  }
  if (task != nullptr) {
    const WeightedNorms weighted = WeightedErrorNorms(*task, error);
    metrics.weighted = true;
    metrics.full_error_2norm = metrics.error_2norm;
    metrics.error_2norm = weighted.two_norm;
    metrics.error_rms_rad = weighted.rms;
  }
  metrics.input_2norm = TotalTwoNorm(input);
  metrics.saturated_samples = record.saturated_samples;
  metrics.diverged = record.diverged;
  return metrics;
}

// What the trials between two changes of the active events share: the
// scenario they fly, its plant and reference, and the controller's model.
// Events whose model is fixed change only the first; those that follow the
// plant change both (scenario_events.h).
struct Phase {
  std::vector<int> flown_events;     // active (indices into Scenario::events)
  std::vector<int> believed_events;  // the active ones the model follows
  Scenario flown;
  std::shared_ptr<const CampaignSetup> plant;   // plant() flies
  std::shared_ptr<const CampaignSetup> belief;  // model, lifted, degrees
  Eigen::MatrixXd reference;                    // rows x 3
  Eigen::VectorXd lifted_reference;             // 3N, instants' targets in
  // The weighted problem of flown.tracking over belief's lifted model
  // (nullptr: the whole trajectory); kept while the law refers to it.
  std::shared_ptr<const TaskLiftedModel> task;
  std::unique_ptr<DisturbanceSet> disturbances;
  std::unique_ptr<TrialRunner> runner;
};

// The phase trial `trial` flies; `previous` (or nullptr) is reused where
// the events leave it unchanged, so a scenario without events builds one.
std::unique_ptr<Phase> MakePhase(const Scenario& base, int trial,
                                 Phase* previous, const LawRegistry& registry) {
  auto phase = std::make_unique<Phase>();
  phase->flown_events = ActiveEvents(base, trial);
  phase->believed_events = FollowedEvents(base, phase->flown_events);
  phase->flown = ApplyEvents(base, phase->flown_events, registry);
  if (previous != nullptr && previous->flown_events == phase->flown_events) {
    phase->plant = previous->plant;
  } else {
    phase->plant =
        std::make_shared<const CampaignSetup>(PrepareCampaign(phase->flown));
  }
  if (previous != nullptr &&
      previous->believed_events == phase->believed_events) {
    phase->belief = previous->belief;
  } else if (phase->believed_events.empty() && phase->flown_events.empty()) {
    phase->belief = phase->plant;  // no event: the nominal model, as built
  } else {
    const Scenario believed =
        ApplyEvents(base, phase->believed_events, registry);
    phase->belief = std::make_shared<const CampaignSetup>(PrepareCampaign(
        believed, /*model_from_true_plant=*/!phase->believed_events.empty()));
  }
  const CampaignSetup& belief = *phase->belief;
  const double ts = phase->flown.timing.sample_period_s;
  // Sampled and lifted as the controller counts samples (its degrees).
  phase->reference = SampleReference(phase->flown.reference, ts, belief.rows);
  phase->lifted_reference =
      TrackedReference(phase->flown, belief, phase->reference);
  if (previous != nullptr && previous->belief == phase->belief &&
      previous->flown.tracking == phase->flown.tracking &&
      previous->flown.law.name == phase->flown.law.name) {
    phase->task = previous->task;
  } else {
    phase->task = MakeTrackingTask(
        phase->flown, belief,
        LawUsesInputLimits(registry, phase->flown.law.name));
  }
  const Plant& plant = phase->plant->plant();
  phase->disturbances = std::make_unique<DisturbanceSet>(
      phase->flown, plant.rotor_positions_m(), plant.model()->opt.timestep);
  phase->runner = std::make_unique<TrialRunner>(
      plant, TrialSettingsOf(phase->flown, belief.rows));
  phase->runner->set_disturbances(phase->disturbances.get());
  return phase;
}

// What the law learns on: the task when tracking is weighted, else G.
const LiftedModel& LawModel(const Phase& phase) {
  if (phase.task) return *phase.task;
  return *phase.belief->lifted;
}

std::vector<std::string> EventNames(const Scenario& base,
                                    const std::vector<int>& events) {
  std::vector<std::string> names;
  for (int i : events) names.push_back(base.events[i].name);
  return names;
}

}  // namespace

CampaignResult RunCampaign(const Scenario& scenario,
                           const LawRegistry& registry,
                           const TrialObserver& observer) {
  using Clock = std::chrono::steady_clock;
  std::unique_ptr<Phase> phase = MakePhase(scenario, 1, nullptr, registry);
  const int num_samples = phase->belief->num_samples;
  CampaignResult result;
  result.relative_degrees = phase->belief->relative_degrees;

  std::unique_ptr<LearningLaw> law = registry.Create(
      phase->flown.law.name, phase->flown.law.settings, kChannelCount);
  result.warnings = law->Reset(LawModel(*phase));

  Eigen::VectorXd input = Eigen::VectorXd::Zero(num_samples * 3);
  for (int k = 1; k <= scenario.trials; ++k) {
    const auto start = Clock::now();
    const Scenario& flown = phase->flown;
    const CampaignSetup& belief = *phase->belief;
    const Eigen::MatrixXd torque =
        TorqueRows(input, num_samples, belief.rows,
                   flown.perturbation.input_delay_samples);
    const std::vector<std::uint64_t> seeds = phase->disturbances->BeginTrial(k);
    TrialRecord record = phase->runner->Run(k, torque, phase->reference);
    record.disturbance_seeds = seeds;
    // Stream 0 of the scenario seed is the measurement noise's.
    record.measurement_seed =
        DeriveSeed(scenario.seed, 0, flown.measurement.repeating ? 0 : k);
    record.measured_rad = IsIdeal(flown.measurement)
                              ? record.output_rad
                              : Measure(record.output_rad, flown.measurement,
                                        record.measurement_seed);
    // The metrics are of the true tracking error; the law learns from what
    // it measured.
    Eigen::VectorXd error =
        Eigen::VectorXd::Constant(num_samples * 3, std::nan(""));
    Eigen::VectorXd measured_error = error;
    if (!record.diverged) {
      error = phase->lifted_reference - belief.Lift(record.output_rad);
      measured_error =
          phase->lifted_reference - belief.Lift(record.measured_rad);
    }
    TrialMetrics metrics =
        TrialMetricsOf(record, error, input,
                       flown.tracking.Active() ? phase->task.get() : nullptr);
    metrics.events = EventNames(scenario, phase->flown_events);
    metrics.law_gain = std::nan("");  // the last trial has no successor
    bool reset = false;
    if (!record.diverged && k < scenario.trials) {
      try {
        // Trial k+1's input comes from its own law and model: events that
        // start there apply first.
        if (!scenario.events.empty()) {
          std::unique_ptr<Phase> next =
              MakePhase(scenario, k + 1, phase.get(), registry);
          reset = ResetsLawAt(scenario, k + 1);
          if (reset || next->flown.law != phase->flown.law) {
            law = registry.Create(next->flown.law.name,
                                  next->flown.law.settings, kChannelCount);
          }
          if (reset || next->flown.law != phase->flown.law ||
              next->belief != phase->belief || next->task != phase->task) {
            for (const std::string& warning : law->Reset(LawModel(*next))) {
              result.warnings.push_back(
                  fmt::format("from trial {}: {}", k + 1, warning));
            }
          }
          if (reset) input.setZero();
          phase = std::move(next);
          // The new phase's task: its weight is the one the law was reset
          // with (the error was measured against this trial's targets).
          if (!reset) {
            input = law->Update(input, LawError(phase->task.get(),
                                                measured_error));
          }
        } else {
          input =
              law->Update(input, LawError(phase->task.get(), measured_error));
        }
        // Inside: a law whose last_gain fails still reports the trial.
        if (!reset) metrics.law_gain = law->last_gain();
      } catch (...) {
        // The trial was flown: report it before the failure.
        metrics.elapsed_s =
            std::chrono::duration<double>(Clock::now() - start).count();
        result.trials.push_back(metrics);
        if (observer) observer(record, metrics);
        throw;
      }
    }
    metrics.elapsed_s =
        std::chrono::duration<double>(Clock::now() - start).count();
    result.trials.push_back(metrics);
    if (observer) observer(record, metrics);
    if (record.diverged) {
      result.diverged = true;
      result.divergence_message =
          fmt::format("trial {} diverged: {}", k, record.divergence_reason);
      break;
    }
    // A law whose update blew up would otherwise show only as an unstable
    // simulation in the next trial.
    // A finite input can still overflow its norm (|u| ~ 1e308).
    if (!input.allFinite() || !std::isfinite(input.norm())) {
      result.diverged = true;
      result.divergence_message = fmt::format(
          "the {} update after trial {} produced {} (law.settings out of "
          "range?)",
          phase->flown.law.name, k,
          input.allFinite() ? "an input whose 2-norm overflows (finite "
                              "samples, |u| near 1e308 N m)"
                            : "a non-finite input");
      break;
    }
  }
  return result;
}

std::vector<std::string> CheckCampaign(const Scenario& scenario,
                                       const LawRegistry& registry) {
  std::unique_ptr<Phase> phase = MakePhase(scenario, 1, nullptr, registry);
  std::unique_ptr<LearningLaw> law = registry.Create(
      phase->flown.law.name, phase->flown.law.settings, kChannelCount);
  std::vector<std::string> warnings = law->Reset(LawModel(*phase));
  // Every phase the events make, built as the run would build it.
  for (int k = 2; k <= scenario.trials && !scenario.events.empty(); ++k) {
    if (ActiveEvents(scenario, k) == phase->flown_events &&
        !ResetsLawAt(scenario, k)) {
      continue;
    }
    std::unique_ptr<Phase> next = MakePhase(scenario, k, phase.get(), registry);
    if (next->flown.law != phase->flown.law || ResetsLawAt(scenario, k)) {
      law = registry.Create(next->flown.law.name, next->flown.law.settings,
                            kChannelCount);
    }
    for (const std::string& warning : law->Reset(LawModel(*next))) {
      warnings.push_back(fmt::format("from trial {}: {}", k, warning));
    }
    phase = std::move(next);
  }
  return warnings;
}

}  // namespace hbird
