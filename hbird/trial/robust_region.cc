#include "hbird/trial/robust_region.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "hbird/ilc/lifted_model.h"
#include "hbird/laws/predicted_convergence.h"
#include "hbird/plant/plant_linearisation.h"
#include "hbird/scenario/scenario_error.h"
#include "hbird/trial/campaign_setup.h"

namespace hbird {
namespace {

std::vector<double> Grid(double low, double high, int points, bool log) {
  if (low == high) return {low};
  std::vector<double> values(points);
  for (int i = 0; i < points; ++i) {
    const double t = static_cast<double>(i) / (points - 1);
    values[i] =
        log ? std::exp(std::log(low) + t * (std::log(high) - std::log(low)))
            : low + t * (high - low);
  }
  values.front() = low;  // the ends exactly as written
  values.back() = high;
  return values;
}

// The scenario's source file for messages.
std::string Where(const Scenario& scenario) {
  return scenario.source_file.empty() ? std::string("scenario")
                                      : scenario.source_file;
}

const char* FormName(LawForm form) {
  switch (form) {
    case LawForm::kFixedLinear:
      return "fixed linear";
    case LawForm::kVaryingGain:
      return "varying gain";
    case LawForm::kOther:
      break;
  }
  return "other";
}

}  // namespace

std::vector<UncertainAxis> UncertainAxes(const UncertaintySettings& u) {
  struct Entry {
    const char* key;
    const std::vector<double>* interval;
    bool log;
  };
  const Entry entries[] = {
      {"inertia_scale_roll", &u.inertia_scale_roll, true},
      {"inertia_scale_pitch", &u.inertia_scale_pitch, true},
      {"inertia_scale_yaw", &u.inertia_scale_yaw, true},
      {"inertia_scale_roll_pitch", &u.inertia_scale_roll_pitch, true},
      {"mass_scale", &u.mass_scale, true},
      {"motor_time_constant_s", &u.motor_time_constant_s, false},
      {"com_offset_x_m", &u.com_offset_x_m, false},
      {"com_offset_y_m", &u.com_offset_y_m, false},
      {"com_offset_z_m", &u.com_offset_z_m, false}};
  std::vector<UncertainAxis> axes;
  for (const Entry& e : entries) {
    if (e.interval->size() != 2) continue;  // the reader allows 0 or 2
    UncertainAxis axis;
    axis.key = std::string("uncertainty.") + e.key;
    axis.low = (*e.interval)[0];
    axis.high = (*e.interval)[1];
    axis.log_spaced = e.log;
    axis.values = Grid(axis.low, axis.high, u.points, e.log);
    axes.push_back(std::move(axis));
  }
  return axes;
}

PerturbationSettings PerturbationAt(const PerturbationSettings& base,
                                    const std::vector<UncertainAxis>& axes,
                                    const std::vector<double>& coordinates) {
  PerturbationSettings p = base;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const std::string key = axes[i].key.substr(sizeof("uncertainty.") - 1);
    const double v = coordinates[i];
    if (key == "inertia_scale_roll") p.inertia_scale[0] = v;
    if (key == "inertia_scale_pitch") p.inertia_scale[1] = v;
    if (key == "inertia_scale_yaw") p.inertia_scale[2] = v;
    if (key == "inertia_scale_roll_pitch") {
      p.inertia_scale[0] = v;
      p.inertia_scale[1] = v;
    }
    if (key == "mass_scale") p.mass_scale = v;
    if (key == "motor_time_constant_s") p.motor_time_constant_s = v;
    if (key == "com_offset_x_m") p.com_offset_m[0] = v;
    if (key == "com_offset_y_m") p.com_offset_m[1] = v;
    if (key == "com_offset_z_m") p.com_offset_m[2] = v;
  }
  return p;
}

RobustRegion ComputeRobustRegion(const Scenario& scenario,
                                 const LawRegistry& registry, int dense_limit) {
  RobustRegion region;
  region.law = scenario.law.name;
  region.trials = scenario.trials;
  region.axes = UncertainAxes(scenario.uncertainty);
  region.frequency_points = scenario.uncertainty.frequency_points;
  region.delay_samples = scenario.perturbation.input_delay_samples;
  if (region.axes.empty()) {
    throw ScenarioError(
        fmt::format("{}: uncertainty: expected at least one interval (e.g. "
                    "inertia_scale_roll_pitch: [0.5, 2]), got none",
                    Where(scenario)));
  }
  if (scenario.controller_model.source == ModelSource::kIdentified) {
    // The certificate needs the controller's state space (the frequency
    // condition) and the true plants linearised beside a nominal one the
    // identified model is not; not certified rather than half certified.
    throw ScenarioError(fmt::format(
        "{}: controller_model.source: hbird robust does not certify an "
        "identified model yet (the uncertainty set perturbs the nominal "
        "plant, which an identified model does not come from); use "
        "source: linearised for the certificate",
        Where(scenario)));
  }
  const CampaignSetup setup = PrepareCampaign(scenario);
  const LiftedModel& g = *setup.lifted;
  region.num_samples = setup.num_samples;
  region.lifted_size = g.output_size();
  if (g.output_size() > dense_limit || g.input_size() > dense_limit) {
    throw ScenarioError(fmt::format(
        "{}: timing.trial_length_s: expected at most {} lifted samples (3N) "
        "for the dense error maps of `hbird robust`, got {}: shorten the "
        "trial or lengthen timing.sample_period_s",
        Where(scenario), dense_limit, g.output_size()));
  }

  std::unique_ptr<LearningLaw> law =
      registry.Create(scenario.law.name, scenario.law.settings, 3);
  law->Reset(g);
  const LawForm form = law->form();
  region.form = FormName(form);

  // The grid, the last axis varying fastest.
  std::vector<std::vector<double>> coordinates(1);
  for (const UncertainAxis& axis : region.axes) {
    std::vector<std::vector<double>> next;
    for (const auto& prefix : coordinates) {
      for (double v : axis.values) {
        next.push_back(prefix);
        next.back().push_back(v);
      }
    }
    coordinates = std::move(next);
  }
  for (auto& c : coordinates) {
    region.points.emplace_back();
    region.points.back().coordinates = std::move(c);
  }

  if (form != LawForm::kFixedLinear) {
    region.not_certified =
        form == LawForm::kVaryingGain
            ? "the law's gain changes from trial to trial (it declares a "
              "varying gain), so no one map I - G_true L describes every "
              "trial: nothing is certified under mismatch (on the nominal "
              "model its own argument holds, e.g. eq. 43 for "
              "gradient-optimal)"
            : "the law does not declare itself u + L e with one fixed L "
              "(form other: plugins, Python and constrained laws by "
              "default): nothing is certified";
    return region;
  }
  region.certifiable = true;
  const Eigen::MatrixXd learning =
      LearningMatrix(*law, g.input_size(), g.output_size());
  const Eigen::MatrixXd g_nominal = g.ToDense();
  region.nominal_norm_2 = MonotoneNorm(g_nominal, learning);
  // Gradient: L = beta G^T to rounding.
  const double gg = g_nominal.squaredNorm();
  const double beta =
      gg > 0 ? (learning.transpose().cwiseProduct(g_nominal)).sum() / gg : 0.0;
  if (beta > 0 && (learning - beta * g_nominal.transpose()).norm() <=
                      1e-9 * learning.norm()) {
    region.gradient = true;
    region.beta = beta;
  }

  const double ts = scenario.timing.sample_period_s;
  for (RobustPoint& point : region.points) {
    const PerturbationSettings p =
        PerturbationAt(scenario.perturbation, region.axes, point.coordinates);
    const Plant truth = Plant::Perturbed(setup.nominal, p);
    const DiscreteLinearModel true_model =
        LinearisePlant(truth, scenario.feedback, ts);
    const DenseLiftedModel undelayed(true_model, setup.num_samples,
                                     setup.relative_degrees);
    const DelayedLiftedModel g_true(undelayed, region.delay_samples);
    const Eigen::MatrixXd g_true_dense = g_true.ToDense();
    point.norm_2 = MonotoneNorm(g_true_dense, learning);
    // Flown: e_{k+1} = (I - G_true L) e_k from e_1 = r.
    const Eigen::VectorXd& r = setup.lifted_reference;
    Eigen::VectorXd norms(scenario.trials);
    Eigen::VectorXd e = r;
    norms[0] = e.norm();
    for (int k = 1; k < scenario.trials; ++k) {
      e -= g_true_dense * (learning * e);
      norms[k] = e.norm();
    }
    const MeasuredContraction flown = MeasureContraction(norms);
    point.flown_final_ratio = flown.final_ratio;
    point.flown_monotone = flown.monotone;
    point.certified = CertifiedMonotone(point.norm_2);
    region.certified_points += point.certified ? 1 : 0;
    if (region.gradient) {
      point.frequency = GradientFrequencyCondition(
          setup.model, true_model, region.delay_samples, region.beta,
          region.frequency_points);
    }
  }
  return region;
}

namespace {

template <typename Predicate>
std::vector<std::pair<double, double>> Runs(const RobustRegion& region,
                                            Predicate holds) {
  std::vector<std::pair<double, double>> intervals;
  if (region.axes.size() != 1) return intervals;
  bool open = false;
  for (const RobustPoint& point : region.points) {
    const double v = point.coordinates[0];
    const bool in = holds(point);
    if (in && !open) intervals.push_back({v, v});
    if (in) intervals.back().second = v;
    open = in;
  }
  return intervals;
}

}  // namespace

std::vector<std::pair<double, double>> CertifiedIntervals(
    const RobustRegion& region) {
  return Runs(region, [](const RobustPoint& p) { return p.certified; });
}

std::vector<std::pair<double, double>> FlownMonotoneIntervals(
    const RobustRegion& region) {
  return Runs(region, [](const RobustPoint& p) { return p.flown_monotone; });
}

}  // namespace hbird
