// The learning-law interface: a law turns the last trial's input and error
// into the next trial's input. Built-in laws subclass it directly; a plugin's
// law does too, and crosses the C boundary of plugin_abi.h through
// plugin_adapter.h.
#ifndef HBIRD_LAWS_LEARNING_LAW_H_
#define HBIRD_LAWS_LEARNING_LAW_H_

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "hbird/ilc/lifted_model.h"

namespace hbird {

// See LearningLaw::form().
enum class LawForm {
  kOther,        // not known to be u + L e with a fixed L: not predicted so
  kFixedLinear,  // u_{k+1} = u_k + L e_k, L the same every trial
  // Not one fixed map, because its gain changes from trial to trial, but
  // FrozenAtLastGain() gives the kFixedLinear law of one trial's gain (built
  // in only: the plugin ABI carries kOther and kFixedLinear).
  kVaryingGain,
};

class LearningLaw {
 public:
  virtual ~LearningLaw() = default;

  // Called once per campaign before trial 1 with the controller's model
  // (which the law may keep a reference to: it outlives the law's use).
  // Heavy precomputation (factorisations) belongs here. Returns warnings for
  // the user (e.g. a gain outside the convergence bound).
  virtual std::vector<std::string> Reset(const LiftedModel& model) = 0;

  // u_{k+1} from u_k and e_k = r - y_k (lifted, see lifted_model.h).
  virtual Eigen::VectorXd Update(const Eigen::VectorXd& input,
                                 const Eigen::VectorXd& error) = 0;

  // Gain actually used by the last Update, for the trial log (beta_k for the
  // gradient laws; NaN where it has no meaning).
  virtual double last_gain() const { return 0.0 / 0.0; }

  // What the law's update is, for predictions made before trial 1
  // (feasibility, the sweep's predicted column). kFixedLinear promises
  // u_{k+1} = u_k + L e_k with one matrix L for every trial (so L e =
  // Update(0, e)); everything else is kOther. The default is kOther, so a law
  // that does not say is never predicted as u + L e.
  virtual LawForm form() const { return LawForm::kOther; }

  // For a kVaryingGain law (gradient-optimal's beta_k, norm-optimal's
  // growing Q_k): the kFixedLinear law that holds the gain of the last Update
  // (not yet Reset), so a prediction can iterate it and say so. nullptr when
  // the law has no such form (then no prediction is made).
  virtual std::unique_ptr<LearningLaw> FrozenAtLastGain() const {
    return nullptr;
  }
};

}  // namespace hbird

#endif  // HBIRD_LAWS_LEARNING_LAW_H_
