// The two objects that cross between hbird and Python: the lifted model as
// Python sees it (LiftedModelHandle) and a Python learning law as hbird
// sees it (PythonLaw, a LearningLaw calling reset(model) and update(u, e)).
#ifndef HBIRD_PYTHON_PYTHON_LAW_H_
#define HBIRD_PYTHON_PYTHON_LAW_H_

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hbird/base/error_kinds.h"
#include "hbird/ilc/lifted_model.h"
#include "hbird/laws/learning_law.h"

namespace hbird::python {

// G for Python: owns its model (controller_model()) or borrows the
// campaign's, which is valid only while that campaign runs (then every call
// raises hbird.Error instead of touching freed memory).
class LiftedModelHandle {
 public:
  explicit LiftedModelHandle(std::shared_ptr<const LiftedModel> owned);
  LiftedModelHandle(const LiftedModel* borrowed,
                    std::shared_ptr<const bool> alive);

  int num_samples() const { return Get().num_samples(); }
  int num_inputs() const { return Get().num_inputs(); }
  int num_outputs() const { return Get().num_outputs(); }
  int input_size() const { return Get().input_size(); }
  int output_size() const { return Get().output_size(); }
  std::vector<int> relative_degrees() const { return Get().relative_degrees(); }
  // The task's box per input channel, N m (ilc/task_lifted_model.h): the
  // torque authority about hover for a law with `uses_input_limits = True`;
  // -inf / +inf where the law is given none.
  Eigen::VectorXd InputLower() const;
  Eigen::VectorXd InputUpper() const;
  // Raise hbird.Error on a size mismatch.
  Eigen::VectorXd Apply(const Eigen::VectorXd& u) const;
  Eigen::VectorXd Adjoint(const Eigen::VectorXd& e) const;
  Eigen::MatrixXd Dense(double max_bytes) const;
  // The same for numpy arrays of either layout: flat (N m,) or by sample
  // (N, m); the result has the layout given ((N p,) or (N, p)).
  pybind11::array ApplyArray(const pybind11::array& u) const;
  pybind11::array AdjointArray(const pybind11::array& e) const;

 private:
  const LiftedModel& Get() const;

  std::shared_ptr<const LiftedModel> owned_;
  const LiftedModel* model_ = nullptr;
  std::shared_ptr<const bool> alive_;  // null: owned, always alive
};

// What Python raised inside a campaign (a law's callback, or Ctrl-C seen
// between trials), kept so that run_campaign raises that very exception,
// its type and traceback intact, once the campaign has unwound. Destroyed
// with the GIL held (pybind11's error_already_set takes it itself).
struct PendingPythonError {
  std::optional<pybind11::error_already_set> error;
};

// Thrown through the campaign when PendingPythonError holds the error: what()
// says where it happened, for a caller that cannot raise the original.
class PythonRaised : public RunError {
 public:
  using RunError::RunError;
};

// The names of the methods a Python law must have, checked before trial 1:
// throws pybind11::type_error naming the missing one.
void CheckPythonLaw(pybind11::handle law);

// A Python object with reset(model) -> optional list of warnings and
// update(u, e) -> u (numpy arrays, lifted), optionally last_gain() and a
// law_form attribute: "fixed_linear" (u + L e with one L for every trial,
// predicted as such) or "other" (the default when it is absent). Runs with
// the GIL taken per call; a Python exception is stored in `pending` and
// thrown on as PythonRaised; a wrong result becomes a PluginError naming
// the law.
class PythonLaw final : public LearningLaw {
 public:
  // `law` is borrowed; the caller keeps it alive.
  PythonLaw(PyObject* law, std::shared_ptr<PendingPythonError> pending);
  ~PythonLaw() override;

  std::vector<std::string> Reset(const LiftedModel& model) override;
  Eigen::VectorXd Update(const Eigen::VectorXd& input,
                         const Eigen::VectorXd& error) override;
  double last_gain() const override;
  // Throws PluginError if law_form is neither word.
  LawForm form() const override;

 private:
  [[noreturn]] void Fail(const std::string& what) const;
  // Keeps `error` for run_campaign and throws PythonRaised.
  [[noreturn]] void Raise(const pybind11::error_already_set& error,
                          const std::string& where) const;

  PyObject* law_;
  std::shared_ptr<PendingPythonError> pending_;
  std::string name_;
  const LiftedModel* model_ = nullptr;
  std::shared_ptr<bool> alive_;
  int updates_ = 0;
};

}  // namespace hbird::python

#endif  // HBIRD_PYTHON_PYTHON_LAW_H_
