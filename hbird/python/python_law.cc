#include "hbird/python/python_law.h"

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "hbird/ilc/task_lifted_model.h"
#include "hbird/laws/plugin_law.h"

namespace py = pybind11;

namespace hbird::python {

LiftedModelHandle::LiftedModelHandle(std::shared_ptr<const LiftedModel> owned)
    : owned_(std::move(owned)), model_(owned_.get()) {}

LiftedModelHandle::LiftedModelHandle(const LiftedModel* borrowed,
                                     std::shared_ptr<const bool> alive)
    : model_(borrowed), alive_(std::move(alive)) {}

const LiftedModel& LiftedModelHandle::Get() const {
  if (alive_ != nullptr && !*alive_) {
    throw std::runtime_error(
        "this lifted model belonged to a campaign that has finished (use "
        "hbird.controller_model(scenario) for one of your own)");
  }
  return *model_;
}

Eigen::VectorXd LiftedModelHandle::Apply(const Eigen::VectorXd& u) const {
  const LiftedModel& g = Get();
  if (u.size() != g.input_size()) {
    throw std::runtime_error(
        fmt::format("LiftedModel.apply: u has {} numbers, expected {} (N m)",
                    u.size(), g.input_size()));
  }
  return g.Apply(u);
}

Eigen::VectorXd LiftedModelHandle::Adjoint(const Eigen::VectorXd& e) const {
  const LiftedModel& g = Get();
  if (e.size() != g.output_size()) {
    throw std::runtime_error(
        fmt::format("LiftedModel.adjoint: e has {} numbers, expected {} (N p)",
                    e.size(), g.output_size()));
  }
  return g.Adjoint(e);
}

namespace {

using DoubleArray =
    py::array_t<double, py::array::c_style | py::array::forcecast>;

// A lifted vector from numpy: flat (N * channels,) or by sample
// (N, channels), both the same numbers in the same order (element
// n * channels + i is channel i at sample n). Sets `by_sample`.
Eigen::VectorXd LiftedFrom(const py::array& given, int samples, int channels,
                           const char* what, bool* by_sample) {
  const DoubleArray array = DoubleArray::ensure(given);
  if (!array) {
    PyErr_Clear();
    throw py::type_error(fmt::format("{}: expected an array of numbers", what));
  }
  const bool flat = array.ndim() == 1 && array.shape(0) == samples * channels;
  *by_sample = array.ndim() == 2 && array.shape(0) == samples &&
               array.shape(1) == channels;
  if (!flat && !*by_sample) {
    std::string shape;
    for (py::ssize_t d = 0; d < array.ndim(); ++d) {
      if (d > 0) shape += ", ";
      shape += std::to_string(array.shape(d));
    }
    throw py::value_error(
        fmt::format("{}: expected shape ({},) or ({}, {}), got ({}{})", what,
                    samples * channels, samples, channels, shape,
                    array.ndim() == 1 ? "," : ""));
  }
  return Eigen::Map<const Eigen::VectorXd>(array.data(), array.size());
}

py::array LiftedTo(const Eigen::VectorXd& v, int samples, int channels,
                   bool by_sample) {
  DoubleArray out =
      by_sample ? DoubleArray({samples, channels}) : DoubleArray(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

}  // namespace

Eigen::VectorXd LiftedModelHandle::InputLower() const {
  const TaskLiftedModel* task = TaskOf(Get());
  if (task != nullptr && task->input_lower().size() == num_inputs()) {
    return task->input_lower();
  }
  return Eigen::VectorXd::Constant(num_inputs(),
                                   -std::numeric_limits<double>::infinity());
}

Eigen::VectorXd LiftedModelHandle::InputUpper() const {
  const TaskLiftedModel* task = TaskOf(Get());
  if (task != nullptr && task->input_upper().size() == num_inputs()) {
    return task->input_upper();
  }
  return Eigen::VectorXd::Constant(num_inputs(),
                                   std::numeric_limits<double>::infinity());
}

Eigen::MatrixXd LiftedModelHandle::Dense(double max_bytes) const {
  const LiftedModel& g = Get();
  const double bytes = 8.0 * g.output_size() * g.input_size();
  if (bytes > max_bytes) {
    throw std::runtime_error(fmt::format(
        "LiftedModel.dense: {} x {} needs {:.0f} bytes, above max_bytes {:.0f}",
        g.output_size(), g.input_size(), bytes, max_bytes));
  }
  return g.ToDense();
}

py::array LiftedModelHandle::ApplyArray(const py::array& u) const {
  const LiftedModel& g = Get();
  bool by_sample = false;
  const Eigen::VectorXd flat = LiftedFrom(u, g.num_samples(), g.num_inputs(),
                                          "LiftedModel.apply: u", &by_sample);
  return LiftedTo(g.Apply(flat), g.num_samples(), g.num_outputs(), by_sample);
}

py::array LiftedModelHandle::AdjointArray(const py::array& e) const {
  const LiftedModel& g = Get();
  bool by_sample = false;
  const Eigen::VectorXd flat = LiftedFrom(e, g.num_samples(), g.num_outputs(),
                                          "LiftedModel.adjoint: e", &by_sample);
  return LiftedTo(g.Adjoint(flat), g.num_samples(), g.num_inputs(), by_sample);
}

void CheckPythonLaw(py::handle law) {
  const std::string name = py::str(py::type::of(law).attr("__name__"));
  for (const char* method : {"reset", "update"}) {
    if (!py::hasattr(law, method) ||
        !PyCallable_Check(law.attr(method).ptr())) {
      throw py::type_error(fmt::format(
          "python law '{}' has no {} method (a law needs reset(model) and "
          "update(u, e) -> u)",
          name, method));
    }
  }
}

PythonLaw::PythonLaw(PyObject* law, std::shared_ptr<PendingPythonError> pending)
    : law_(law), pending_(std::move(pending)) {
  py::gil_scoped_acquire gil;
  Py_INCREF(law_);
  name_ = py::str(py::type::of(py::handle(law_)).attr("__name__"));
}

PythonLaw::~PythonLaw() {
  py::gil_scoped_acquire gil;
  if (alive_ != nullptr) *alive_ = false;
  Py_DECREF(law_);
}

void PythonLaw::Fail(const std::string& what) const {
  throw PluginError(fmt::format("python law '{}': {}", name_, what));
}

void PythonLaw::Raise(const py::error_already_set& error,
                      const std::string& where) const {
  const std::string type = py::str(error.type().attr("__name__"));
  if (pending_ != nullptr && !pending_->error) pending_->error.emplace(error);
  throw PythonRaised(
      fmt::format("python law '{}': {} raised {}", name_, where, type));
}

std::vector<std::string> PythonLaw::Reset(const LiftedModel& model) {
  py::gil_scoped_acquire gil;
  if (alive_ != nullptr) *alive_ = false;  // an earlier campaign's model
  alive_ = std::make_shared<bool>(true);
  model_ = &model;
  updates_ = 0;
  std::vector<std::string> warnings;
  try {
    const py::object result =
        py::handle(law_).attr("reset")(LiftedModelHandle(&model, alive_));
    if (!result.is_none()) warnings = result.cast<std::vector<std::string>>();
  } catch (const py::error_already_set& error) {
    Raise(error, "reset");
  } catch (const py::cast_error&) {
    Fail("reset must return None or a list of warning strings");
  }
  return warnings;
}

Eigen::VectorXd PythonLaw::Update(const Eigen::VectorXd& input,
                                  const Eigen::VectorXd& error) {
  py::gil_scoped_acquire gil;
  ++updates_;
  Eigen::VectorXd next;
  try {
    // A law with `by_sample = True` is given (N, channels) arrays; either
    // layout may come back.
    const py::handle law(law_);
    const bool by_sample =
        py::hasattr(law, "by_sample") && py::bool_(law.attr("by_sample"));
    const int samples = model_->num_samples();
    const py::object result =
        by_sample ? law.attr("update")(
                        LiftedTo(input, samples, model_->num_inputs(), true),
                        LiftedTo(error, samples, model_->num_outputs(), true))
                  : law.attr("update")(py::cast(input), py::cast(error));
    const DoubleArray array = DoubleArray::ensure(result);
    const bool one_row_per_sample = array && array.ndim() == 2 &&
                                    array.shape(0) == samples &&
                                    array.shape(1) == model_->num_inputs();
    if (!array || (array.ndim() != 1 && !one_row_per_sample)) {
      PyErr_Clear();  // ensure() leaves the conversion's error set
      Fail(
          fmt::format("update after trial {} must return a 1-D array of "
                      "numbers or one row per sample ({}, {})",
                      updates_, samples, model_->num_inputs()));
    }
    next = Eigen::Map<const Eigen::VectorXd>(array.data(), array.size());
  } catch (const py::error_already_set& e) {
    Raise(e, fmt::format("update after trial {}", updates_));
  }
  if (next.size() != input.size()) {
    Fail(
        fmt::format("update after trial {} returned {} numbers, expected {} "
                    "(N m)",
                    updates_, next.size(), input.size()));
  }
  for (Eigen::Index i = 0; i < next.size(); ++i) {
    if (!std::isfinite(next[i])) {
      Fail(
          fmt::format("update after trial {} returned a non-finite value "
                      "({}) at element {}",
                      updates_, next[i], i));
    }
  }
  return next;
}

// No last_gain method: NaN (the law has no scalar gain). One that raises
// stops the campaign with its exception, as every other callback does.
double PythonLaw::last_gain() const {
  py::gil_scoped_acquire gil;
  const py::handle law(law_);
  try {
    if (!py::hasattr(law, "last_gain")) {
      return std::numeric_limits<double>::quiet_NaN();
    }
    return law.attr("last_gain")().cast<double>();
  } catch (const py::error_already_set& error) {
    Raise(error, fmt::format("last_gain after trial {}", updates_));
  } catch (const py::cast_error&) {
    Fail(
        fmt::format("last_gain after trial {} must return a number", updates_));
  }
}

LawForm PythonLaw::form() const {
  py::gil_scoped_acquire gil;
  const py::handle law(law_);
  try {
    if (!py::hasattr(law, "law_form")) return LawForm::kOther;
    const py::object value = law.attr("law_form");
    if (py::isinstance<py::str>(value)) {
      const std::string word = value.cast<std::string>();
      if (word == "fixed_linear") return LawForm::kFixedLinear;
      if (word == "other") return LawForm::kOther;
    }
    Fail("law_form must be 'fixed_linear' or 'other', got " +
         py::repr(value).cast<std::string>());
  } catch (const py::error_already_set& error) {
    Raise(error, "law_form");
  }
}

}  // namespace hbird::python
