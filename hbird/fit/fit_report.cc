// fit_runner.h's two outputs: the terminal summary and the result files.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "hbird/base/atomic_file.h"
#include "hbird/base/directory_lock.h"
#include "hbird/base/json_number.h"
#include "hbird/fit/fit_runner.h"
#include "hbird/output/previous_results.h"

namespace hbird {
namespace fs = std::filesystem;
namespace {

using Json = nlohmann::json;

Json ResidualsJson(const CurveFit& fit) {
  Json out = Json::array();
  for (const TrialResidual& r : fit.residuals) {
    out.push_back({{"trial", r.trial},
                   {"measured_ratio", JsonNumber<Json>(r.measured_ratio)},
                   {"fitted_ratio", JsonNumber<Json>(r.simulated_ratio)},
                   {"log_residual", JsonNumber<Json>(r.log_residual)},
                   {"held_out", r.held_out}});
  }
  return out;
}

Json NumbersJson(const std::vector<double>& values) {
  Json out = Json::array();
  for (const double v : values) out.push_back(JsonNumber<Json>(v));
  return out;
}

Json OutcomesJson(const std::vector<OptimisationOutcome>& outcomes) {
  Json out = Json::array();
  for (const OptimisationOutcome& o : outcomes) {
    out.push_back({{"start_values", NumbersJson(o.start_values)},
                   {"values", NumbersJson(o.values)},
                   {"objective", JsonNumber<Json>(o.best.objective)},
                   {"evaluations", o.evaluations},
                   {"stop_reason", o.stop_reason}});
  }
  return out;
}

std::string Interval(double low, double high, const FittedParameter& p) {
  if (std::isnan(low)) return "-";
  if (std::isinf(high) || std::isinf(low)) return "unbounded";
  if (low < p.low && high > p.high) return "wider than the range";
  return fmt::format("[{:.4g}, {:.4g}]", low, high);
}

}  // namespace

std::string FitSummaryText(const FitSpec& spec, const FitResult& result) {
  std::string text = fmt::format(
      "fit: {} against {} ({} campaigns over {} start(s), {}; {})\n", spec.file,
      spec.target.description, result.evaluations, result.starts.size(),
      result.algorithm, result.stop_reason);
  text += fmt::format(
      "objective sum (ln ratio residual)^2 = {:.4g} over {} "
      "fitted ratios, {} parameters\n",
      result.best.objective, spec.target.FittedRatios(),
      spec.parameters.size());
  if (spec.allow_underdetermined &&
      static_cast<int>(spec.parameters.size()) >= spec.target.FittedRatios()) {
    text +=
        "  WARNING: at least as many parameters as fitted ratios "
        "(allow_underdetermined): the values are one of many fits\n";
  }
  for (const FittedParameter& p : result.parameters) {
    text += fmt::format(
        "  {} = {:.6g}  (range {:.4g} .. {:.4g}; objective spread "
        "{:.3g}{}{})\n",
        p.key, p.value, p.low, p.high, p.objective_spread,
        p.identifiable ? ""
                       : fmt::format(" < {:.3g}: not identifiable alone",
                                     spec.identifiability_threshold),
        p.at_bound.empty()
            ? ""
            : fmt::format("; AT THE {} END OF ITS RANGE: the range chose it",
                          p.at_bound == "low" ? "LOW" : "HIGH"));
    if (!std::isnan(p.linear_low) || !std::isnan(p.bootstrap_low)) {
      text += fmt::format(
          "      95% interval: linearised {}, bootstrap {}{}\n",
          Interval(p.linear_low, p.linear_high, p),
          Interval(p.bootstrap_low, p.bootstrap_high, p),
          p.bootstrap_at_bound > 0
              ? fmt::format(" ({} of {} replicas at a range "
                            "end)",
                            p.bootstrap_at_bound, result.replicas.size())
              : "");
    }
  }
  int unconverged = 0;
  for (const OptimisationOutcome& r : result.replicas) {
    if (r.stop_reason == "max_evaluations reached") ++unconverged;
  }
  if (unconverged > 0) {
    text += fmt::format(
        "  note: {} of {} bootstrap replicas stopped at "
        "fit.bootstrap.max_evaluations: their spread understates the "
        "interval\n",
        unconverged, result.replicas.size());
  }
  if (!spec.target.relative_uncertainty.empty()) {
    text += "  intervals from the target's uncertainty: " +
            spec.target.uncertainty_source + "\n";
    if (result.joint.misfit_scale > 1.0) {
      text += fmt::format(
          "  the residuals are {:.3g} times what that uncertainty explains "
          "(reduced chi-square {:.3g}): the model, not the data, limits the "
          "fit; the linearised intervals are widened by that factor\n",
          result.joint.misfit_scale, result.joint.reduced_chi_square);
    } else if (std::isnan(result.joint.reduced_chi_square)) {
      text +=
          "  no degrees of freedom left (parameters = fitted ratios): "
          "the misfit cannot be judged\n";
    }
  } else {
    text +=
        "  no intervals: the target states no uncertainty "
        "(fit.target.relative_uncertainty)\n";
  }
  std::string singular;
  for (const double s : result.joint.singular_values) {
    singular += fmt::format("{}{:.3g}", singular.empty() ? "" : ", ", s);
  }
  text += fmt::format(
      "  joint: singular values of d(ln residual)/d(ln parameter) {}; "
      "condition number {:.3g}\n",
      singular, result.joint.condition_number);
  if (result.joint.undetermined.empty()) {
    text +=
        "  every parameter combination is determined (a factor of 2 in "
        "any moves the objective by at least the threshold)\n";
  }
  for (const ParameterCombination& c : result.joint.undetermined) {
    text +=
        fmt::format("  NOT DETERMINED jointly: {} (singular value {:.3g})\n",
                    c.text, c.singular_value);
  }
  if (!result.jacobian_note.empty()) {
    text += "  note: " + result.jacobian_note + "\n";
  }
  if (result.starts.size() > 1) {
    text += fmt::format(
        "  {} starts {} (every value within {:.0f}% of the best start's)\n",
        result.starts.size(), result.starts_agree ? "agree" : "DISAGREE",
        100 * kStartAgreement);
    for (std::size_t s = 0; s < result.starts.size(); ++s) {
      std::string values;
      for (const double v : result.starts[s].values) {
        values += fmt::format("{}{:.4g}", values.empty() ? "" : ", ", v);
      }
      const double excess =
          result.starts[s].best.objective - result.best.objective;
      std::string verdict;
      if (!result.starts_agree && static_cast<int>(s) != result.best_start) {
        verdict = excess >= spec.identifiability_threshold
                      ? ": a worse local minimum"
                      : ": as good, elsewhere (see the joint analysis)";
      }
      text += fmt::format("    start {}: objective {:.4g} at {}{}\n", s + 1,
                          result.starts[s].best.objective, values, verdict);
    }
  }
  text += "  trial | measured e_k/e_1 | fitted e_k/e_1 | ln residual\n";
  for (const TrialResidual& r : result.best.residuals) {
    text += fmt::format("  {:5} | {:16.4g} | {:14.4g} | {:+.4f}{}\n", r.trial,
                        r.measured_ratio, r.simulated_ratio, r.log_residual,
                        r.held_out ? "  held out: predicted" : "");
  }
  if (!result.best.failure.empty()) {
    text += "  the fitted campaign failed: " + result.best.failure + "\n";
  }
  return text;
}

void WriteFitResults(const FitSpec& spec, const FitResult& result,
                     const std::string& directory) {
  const DirectoryLock lock(directory);
  MovePreviousResultsAside(directory, FitResultNames());
  const fs::path dir(directory);
  Json parameters = Json::array();
  for (const FittedParameter& p : result.parameters) {
    parameters.push_back(
        {{"key", p.key},
         {"value", JsonNumber<Json>(p.value)},
         {"range", {p.low, p.high}},
         {"at_bound", p.at_bound},
         {"objective_spread", JsonNumber<Json>(p.objective_spread)},
         {"identifiable", p.identifiable},
         {"interval_95_linearised",
          {JsonNumber<Json>(p.linear_low), JsonNumber<Json>(p.linear_high)}},
         {"interval_95_bootstrap",
          {JsonNumber<Json>(p.bootstrap_low),
           JsonNumber<Json>(p.bootstrap_high)}},
         {"bootstrap_replicas_at_bound", p.bootstrap_at_bound},
         {"start_spread", JsonNumber<Json>(p.start_spread)}});
  }
  Json target_trials = Json::array();
  for (std::size_t i = 0; i < spec.target.trials.size(); ++i) {
    target_trials.push_back(
        {{"trial", spec.target.trials[i]},
         {"error_2norm_rad", JsonNumber<Json>(spec.target.error_2norm_rad[i])},
         {"relative_uncertainty",
          JsonNumber<Json>(spec.target.relative_uncertainty.empty()
                               ? std::nan("")
                               : spec.target.relative_uncertainty[i])},
         {"held_out", spec.target.IsHeldOut(spec.target.trials[i])},
         {"fitted_2norm_rad",
          JsonNumber<Json>(i < result.best.simulated_2norm_rad.size()
                               ? result.best.simulated_2norm_rad[i]
                               : std::nan(""))}});
  }
  Json jacobian = Json::array();
  for (Eigen::Index k = 0; k < result.jacobian.rows(); ++k) {
    std::vector<double> row(result.jacobian.cols());
    for (Eigen::Index j = 0; j < result.jacobian.cols(); ++j) {
      row[j] = result.jacobian(k, j);
    }
    jacobian.push_back(NumbersJson(row));
  }
  Json undetermined = Json::array();
  for (const ParameterCombination& c : result.joint.undetermined) {
    undetermined.push_back(
        {{"combination", c.text},
         {"exponents", NumbersJson(c.exponents)},
         {"singular_value", JsonNumber<Json>(c.singular_value)}});
  }
  const Json out = {
      {"fit_file", spec.file},
      {"overrides", spec.overrides},
      {"target",
       {{"description", spec.target.description},
        {"channel", spec.target.channel},
        {"uncertainty_source", spec.target.uncertainty_source},
        {"trials", target_trials}}},
      {"algorithm", result.algorithm},
      {"stop_reason", result.stop_reason},
      {"evaluations", result.evaluations},
      {"identifiability_evaluations", result.identifiability_evaluations},
      {"bootstrap_evaluations", result.bootstrap_evaluations},
      {"identifiability_threshold", spec.identifiability_threshold},
      {"allow_underdetermined", spec.allow_underdetermined},
      {"objective", JsonNumber<Json>(result.best.objective)},
      {"parameters", parameters},
      {"joint",
       {{"coordinates", result.coordinate_names},
        {"jacobian", jacobian},
        {"singular_values", NumbersJson(result.joint.singular_values)},
        {"condition_number", JsonNumber<Json>(result.joint.condition_number)},
        {"chi_square", JsonNumber<Json>(result.joint.chi_square)},
        {"reduced_chi_square",
         JsonNumber<Json>(result.joint.reduced_chi_square)},
        {"misfit_scale", JsonNumber<Json>(result.joint.misfit_scale)},
        {"undetermined", undetermined},
        {"note", result.jacobian_note}}},
      {"starts", OutcomesJson(result.starts)},
      {"best_start", result.best_start + 1},
      {"starts_agree", result.starts_agree},
      {"bootstrap_replicas", OutcomesJson(result.replicas)},
      {"residuals", ResidualsJson(result.best)},
      {"failure", result.best.failure}};
  WriteFileAtomically((dir / "fit.json").string(), out.dump(1) + "\n");
  std::string csv = "trial,measured_ratio,fitted_ratio,log_residual,held_out\n";
  for (const TrialResidual& r : result.best.residuals) {
    csv += fmt::format("{},{},{},{},{}\n", r.trial, r.measured_ratio,
                       r.simulated_ratio, r.log_residual, r.held_out ? 1 : 0);
  }
  WriteFileAtomically((dir / "residuals.csv").string(), csv);
  WriteFileAtomically(
      (dir / "fitted.yaml").string(),
      fmt::format("# Written by hbird fit from {} (target: {}).\n{}", spec.file,
                  spec.target.description, result.fitted_yaml));
}

}  // namespace hbird
