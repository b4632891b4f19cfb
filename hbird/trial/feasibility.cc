#include "hbird/trial/feasibility.h"

#include <fmt/format.h>

#include <cmath>

#include "hbird/base/channels.h"
#include "hbird/ilc/lifted_model.h"
#include "hbird/laws/predicted_convergence.h"
#include "hbird/laws/simulated_prediction.h"
#include "hbird/plant/attitude.h"
#include "hbird/trial/tracking_task.h"

namespace hbird {
namespace {

// Body angular velocity that turns `from` into `to` over `dt`.
Eigen::Vector3d BodyRate(const Eigen::Quaterniond& from,
                         const Eigen::Quaterniond& to, double dt) {
  const Eigen::AngleAxisd turn(from.conjugate() * to);
  return turn.axis() * turn.angle() / dt;
}

}  // namespace

Eigen::MatrixXd ReferenceTorque(const Plant& plant,
                                const Eigen::MatrixXd& reference_rad,
                                double sample_period_s) {
  const int rows = static_cast<int>(reference_rad.rows());
  Eigen::MatrixXd torque = Eigen::MatrixXd::Zero(rows, 3);
  if (rows < 3) return torque;
  // Friction is added below as the steady force it is; the constraint
  // solver's share of it is left out of the inverse.
  UniqueMjModel model = CopyModel(plant.model());
  model->opt.disableflags |= mjDSBL_FRICTIONLOSS;
  UniqueMjData data = MakeData(model.get());
  std::vector<Eigen::Quaterniond> q(rows);
  for (int n = 0; n < rows; ++n) {
    q[n] = QuaternionFromEulerZyx(reference_rad.row(n).transpose());
  }
  std::vector<Eigen::Vector3d> rate(rows);
  for (int n = 0; n < rows; ++n) {
    const int a = std::max(0, n - 1), b = std::min(rows - 1, n + 1);
    rate[n] = BodyRate(q[a], q[b], (b - a) * sample_period_s);
  }
  const PlantSettings& s = plant.settings();
  const double friction = s.joint_frictionloss_nm;
  const int qadr = plant.qpos_address(), dadr = plant.dof_address();
  for (int n = 0; n < rows; ++n) {
    const int a = std::max(0, n - 1), b = std::min(rows - 1, n + 1);
    const Eigen::Vector3d accel =
        (rate[b] - rate[a]) / ((b - a) * sample_period_s);
    mj_resetData(model.get(), data.get());
    data->qpos[qadr] = q[n].w(), data->qpos[qadr + 1] = q[n].x();
    data->qpos[qadr + 2] = q[n].y(), data->qpos[qadr + 3] = q[n].z();
    for (int i = 0; i < 3; ++i) {
      data->qvel[dadr + i] = rate[n][i];
      data->qacc[dadr + i] = accel[i];
    }
    mj_inverse(model.get(), data.get());
    for (int i = 0; i < 3; ++i) {
      const double w = rate[n][i];
      const double dry =
          s.friction_model == FrictionModel::kSmooth
              ? friction * std::tanh(w / s.friction_smoothing_radps)
              : (w > 0   ? friction
                 : w < 0 ? -friction
                         : 0.0);
      torque(n, i) = data->qfrc_inverse[dadr + i] + dry;
    }
  }
  return torque;
}

namespace {

// The contraction part of CheckFeasibility, on the problem the law learns
// (`g`, the trial-1 error `e1`); may throw (from the law).
void PredictContractionOf(const Scenario& scenario, const LiftedModel& g,
                          const Eigen::VectorXd& e1,
                          const LawRegistry& registry,
                          const FeasibilityOptions& options, Feasibility* out);

}  // namespace

Feasibility CheckFeasibility(const Scenario& scenario,
                             const CampaignSetup& setup,
                             const LawRegistry& registry,
                             const FeasibilityOptions& options) {
  Feasibility f;
  const Plant& plant = setup.plant();
  const Eigen::MatrixXd torque =
      ReferenceTorque(plant, setup.reference, scenario.timing.sample_period_s);
  f.peak_torque_nm = torque.cwiseAbs().colwise().maxCoeff().transpose();
  f.authority_nm = plant.TorqueAuthority();
  for (int c = 0; c < 3; ++c) {
    const double need = f.peak_torque_nm[c], have = f.authority_nm[c];
    if (need > have) {
      f.warnings.push_back(fmt::format(
          "the reference needs {:.3g} N m on {}, above the {:.3g} N m the "
          "rotors give about the collective thrust: the rotors will saturate "
          "(reduce the {} reference's amplitude or slope, or raise "
          "plant.omega_max_rad_s)",
          need, kChannelNames[c], have, kChannelNames[c]));
    } else if (need > kAuthorityMargin * have) {
      f.warnings.push_back(fmt::format(
          "the reference needs {:.3g} N m on {}, {:.0f}% of the {:.3g} N m "
          "authority: disturbances and the transient will saturate the rotors",
          need, kChannelNames[c], 100.0 * need / have, have, kChannelNames[c]));
    }
  }

  // With `tracking:` the law learns the weighted problem: predict that one.
  const std::unique_ptr<TaskLiftedModel> task = MakeTrackingTask(
      scenario, setup, LawUsesInputLimits(registry, scenario.law.name));
  const LiftedModel& g =
      task ? static_cast<const LiftedModel&>(*task) : *setup.lifted;
  const double sigma = LargestSingularValue(g);
  f.gain_bound = 2.0 / (sigma * sigma);
  const Feasibility torque_only = f;
  try {
    // Trial 1: u = 0.
    const Eigen::VectorXd e1 = LawError(task.get(), setup.lifted_reference);
    PredictContractionOf(scenario, g, e1, registry, options, &f);
  } catch (const std::exception& error) {
    f = torque_only;
    f.prediction_skipped = fmt::format("the prediction of law '{}' failed: {}",
                                       scenario.law.name, error.what());
  }
  return f;
}

namespace {

void PredictContractionOf(const Scenario& scenario, const LiftedModel& g,
                          const Eigen::VectorXd& e1,
                          const LawRegistry& registry,
                          const FeasibilityOptions& options, Feasibility* out) {
  Feasibility& f = *out;
  auto created = registry.Create(scenario.law.name, scenario.law.settings, 3);
  created->Reset(g);
  const bool other = created->form() == LawForm::kOther;
  LinearPrediction plan =
      PlanLinearPrediction(std::move(created), scenario.law.name, g, e1);
  f.fixed_map = !plan.frozen;
  if (plan.law == nullptr && other && options.predict_by_update_s > 0) {
    // Asked for: the law's own update on the nominal model, a fresh law.
    auto law = registry.Create(scenario.law.name, scenario.law.settings, 3);
    law->Reset(g);
    const SimulatedPrediction s = SimulateOwnUpdate(
        *law, g, e1, scenario.trials, options.predict_by_update_s);
    f.by_own_update = true;
    f.fixed_map = false;
    f.own_update_trials = static_cast<int>(s.error_norms.size());
    f.own_update_requested = s.trials_requested;
    f.own_update_complete = s.complete;
    f.own_update_seconds = s.seconds;
    f.predicted_final_ratio = s.final_ratio;
    f.predicted_monotone = s.monotone;
    if (!s.complete) {
      f.warnings.push_back(fmt::format(
          "the prediction by the law's own update stopped at the "
          "{:.3g} s limit after {} of {} trials (raise "
          "--predict-by-update)",
          options.predict_by_update_s, f.own_update_trials, scenario.trials));
    }
    return;
  }
  if (plan.law == nullptr) {
    f.prediction_skipped = plan.skipped;
    if (other) {
      f.prediction_skipped +=
          " (--predict-by-update SECONDS runs its own update on the model)";
    }
    return;
  }
  LearningLaw* law = plan.law.get();
  const bool with_spectrum = g.output_size() <= kFeasibilityDenseLimit;
  const ContractionPrediction p =
      PredictContraction(*law, g, e1, scenario.trials, with_spectrum);
  f.predicted_final_ratio = p.final_ratio;
  if (scenario.trials < 2) {
    f.ratio_undefined = "a campaign of one trial learns nothing";
  } else if (e1.norm() == 0.0) {
    f.ratio_undefined = "the first error is zero: nothing to learn";
  }
  f.predicted_monotone = p.monotone;
  f.spectral_radius = p.spectral_radius;
  f.norm_2 = p.norm_2;
  // Is L = beta G^T? Compare one step with G^T e.
  const Eigen::VectorXd step = LearningStep(*law, e1, g.input_size());
  const Eigen::VectorXd adjoint = g.Adjoint(e1);
  const double beta = adjoint.squaredNorm() > 0
                          ? step.dot(adjoint) / adjoint.squaredNorm()
                          : Feasibility::kNaN;
  if (std::isfinite(beta) &&
      (step - beta * adjoint).norm() <= 1e-9 * step.norm()) {
    f.gradient_gain = beta;
  }

  // A zero reference (e_1 = 0) has nothing to learn: its ratio is NaN.
  const bool diverges =
      (!std::isnan(p.final_ratio) && p.final_ratio >= 1.0) ||
      (std::isfinite(p.spectral_radius) && p.spectral_radius > 1.0 + 1e-9);
  if (std::isfinite(f.gradient_gain) && f.gradient_gain >= f.gain_bound) {
    f.warnings.push_back(fmt::format(
        "the law's gain {:.3g} is at or above the monotone bound 2 / "
        "sigma_max(G)^2 = {:.3g}: the error will grow (lower law.settings "
        "beta below {:.3g})",
        f.gradient_gain, f.gain_bound, f.gain_bound));
  } else if (diverges) {
    f.warnings.push_back(fmt::format(
        "the law is predicted to diverge on the nominal model (||e_K|| / "
        "||e_1|| = {:.3g}): lower its gain (law.settings) or weight the "
        "input more",
        p.final_ratio));
  } else if (!p.monotone) {
    f.warnings.push_back(
        "the error is predicted not to fall every trial on the nominal model "
        "(||E||_2 >= 1 for this e_1): expect a transient rise before it "
        "converges");
  }
}

}  // namespace

std::vector<std::string> FeasibilityLines(const Feasibility& f) {
  std::vector<std::string> lines;
  lines.push_back(fmt::format(
      "peak torque the reference needs (roll, pitch, yaw) {:.3g}, {:.3g}, "
      "{:.3g} N m; authority about the collective {:.3g}, {:.3g}, {:.3g} N m",
      f.peak_torque_nm[0], f.peak_torque_nm[1], f.peak_torque_nm[2],
      f.authority_nm[0], f.authority_nm[1], f.authority_nm[2]));
  if (!f.prediction_skipped.empty()) {
    lines.push_back("no contraction prediction: " + f.prediction_skipped);
    lines.push_back(fmt::format(
        "monotone gain bound of a gradient step 2 / sigma_max(G)^2 = {:.4g}",
        f.gain_bound));
    return lines;
  }
  if (f.by_own_update) {
    lines.push_back(fmt::format(
        "predicted on the nominal model by the law's own update ({} of {} "
        "trials): ||e_last|| / ||e_1|| = {:.3g}{}",
        f.own_update_trials, f.own_update_requested, f.predicted_final_ratio,
        f.predicted_monotone ? " (monotone)" : " (not monotone)"));
    lines.push_back(fmt::format(
        "monotone gain bound of a gradient step 2 / sigma_max(G)^2 = {:.4g}",
        f.gain_bound));
    return lines;
  }
  std::string spectrum =
      std::isfinite(f.spectral_radius)
          ? fmt::format("rho(E) {:.6g}, ||E||_2 {:.6g}", f.spectral_radius,
                        f.norm_2)
          : fmt::format("rho(E) and ||E||_2 not formed (3N above {})",
                        kFeasibilityDenseLimit);
  const std::string ratio =
      f.ratio_undefined.empty()
          ? fmt::format("= {:.3g}{}", f.predicted_final_ratio,
                        f.predicted_monotone ? " (monotone)"
                                             : " (not monotone)")
          : fmt::format("not defined ({})", f.ratio_undefined);
  lines.push_back(fmt::format(
      "predicted on the nominal model{}: ||e_K|| / ||e_1|| {}, {}",
      f.fixed_map ? "" : " (gain frozen at its first value)", ratio,
      spectrum));
  std::string gain = fmt::format(
      "monotone gain bound 2 / sigma_max(G)^2 = {:.4g}", f.gain_bound);
  if (std::isfinite(f.gradient_gain)) {
    gain += fmt::format(", the law's gain {:.4g}", f.gradient_gain);
  }
  lines.push_back(gain);
  return lines;
}

}  // namespace hbird
