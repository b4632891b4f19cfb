// The `hbird` Python module (pybind11): load and validate scenarios, run
// campaigns and get their metrics and time series as numpy arrays, the
// controller's lifted model as operators (and dense for small N), and
// learning laws written as Python classes. Errors arrive as hbird.Error
// (hbird.InputError for bad input) with the command line's messages.
#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "hbird/base/version.h"
#include "hbird/ilc/lifted_model.h"
#include "hbird/laws/law_registry.h"
#include "hbird/laws/plugin_abi.h"
#include "hbird/laws/plugin_law.h"
#include "hbird/laws/plugin_loader.h"
#include "hbird/plant/controller_model.h"
#include "hbird/plant/mujoco_messages.h"
#include "hbird/plant/plant.h"
#include "hbird/python/python_law.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/trial/campaign.h"
#include "hbird/trial/campaign_setup.h"

namespace py = pybind11;

namespace hbird::python {
namespace {

// A scenario and the registry it was read with (which holds its plugins).
struct PyScenario {
  Scenario scenario;
  std::shared_ptr<LawRegistry> registry;
};

// `plugins` are the caller's own (consented); those the scenario names are
// opened only with `allow_plugins` (docs/trust.md).
std::shared_ptr<LawRegistry> RegistryWith(
    const std::vector<std::string>& plugins, bool allow_plugins = false) {
  auto registry = std::make_shared<LawRegistry>(LawRegistry::Builtin());
  registry->set_consent(
      {allow_plugins,
       "pass allow_plugins=True, or load it yourself with plugins=[PATH]"});
  for (const std::string& plugin : plugins) LoadLawPlugin(plugin, *registry);
  return registry;
}

PyScenario LoadScenario(const std::string& path,
                        const std::vector<std::string>& overrides,
                        const std::vector<std::string>& plugins,
                        bool allow_plugins) {
  PyScenario result{{}, RegistryWith(plugins, allow_plugins)};
  result.scenario = LoadScenarioFile(path, *result.registry, overrides);
  return result;
}

PyScenario ParseScenarioText(const std::string& text,
                             const std::string& source_name,
                             const std::vector<std::string>& overrides,
                             const std::vector<std::string>& plugins,
                             bool allow_plugins) {
  PyScenario result{{}, RegistryWith(plugins, allow_plugins)};
  result.scenario =
      ParseScenario(text, source_name, *result.registry, overrides);
  return result;
}

int NumSamples(const Scenario& scenario) {
  return static_cast<int>(std::lround(scenario.timing.trial_length_s /
                                      scenario.timing.sample_period_s));
}

// The controller's lifted model, built as the campaign builds it (and
// refused as the campaign would refuse it, naming the file and the key).
LiftedModelHandle ControllerModel(const PyScenario& s) {
  CampaignSetup setup = PrepareCampaign(s.scenario);
  return LiftedModelHandle(
      std::shared_ptr<const LiftedModel>(std::move(setup.lifted)));
}

py::dict Record(const TrialRecord& r) {
  py::dict d;
  d["trial"] = r.trial;
  d["time_s"] = r.time_s;
  d["reference_rad"] = r.reference_rad;
  d["output_rad"] = r.output_rad;
  d["measured_rad"] = r.measured_rad;
  d["requested_torque_nm"] = r.requested_torque_nm;
  d["applied_torque_nm"] = r.applied_torque_nm;
  d["disturbance_wrench"] = r.disturbance_wrench;
  return d;
}

// The campaign's metrics (and records) as numpy arrays: what run_campaign
// returns, and what an exception leaving it carries as `result`.
py::dict ResultDict(const std::string& law_name,
                    const std::vector<TrialMetrics>& trials,
                    const std::vector<TrialRecord>& records,
                    const CampaignResult& result, bool complete) {
  const Eigen::Index k = static_cast<Eigen::Index>(trials.size());
  Eigen::MatrixXd error_2norm(k, 3), error_rms(k, 3), full_error_2norm(k, 3);
  Eigen::VectorXd input_2norm(k), law_gain(k), elapsed(k);
  Eigen::VectorXi saturated(k);
  for (Eigen::Index i = 0; i < k; ++i) {
    const TrialMetrics& m = trials[i];
    for (int c = 0; c < 3; ++c) {
      error_2norm(i, c) = m.error_2norm[c];
      error_rms(i, c) = m.error_rms_rad[c];
      full_error_2norm(i, c) =
          m.weighted ? m.full_error_2norm[c] : m.error_2norm[c];
    }
    input_2norm[i] = m.input_2norm;
    law_gain[i] = m.law_gain;
    elapsed[i] = m.elapsed_s;
    saturated[i] = m.saturated_samples;
  }
  py::dict out;
  out["law"] = law_name;
  out["complete"] = complete;        // false: stopped early (see the exception)
  out["error_2norm"] = error_2norm;  // rad, K x 3 (roll, pitch, yaw)
  out["error_rms_rad"] = error_rms;
  // The unweighted norm over the whole trial (= error_2norm without
  // `tracking:`; with it, error_2norm is the weighted norm the law learns).
  out["full_error_2norm"] = full_error_2norm;
  out["input_2norm"] = input_2norm;
  out["law_gain"] = law_gain;
  out["saturated_samples"] = saturated;
  out["elapsed_s"] = elapsed;
  out["diverged"] = result.diverged;
  out["divergence_message"] = result.divergence_message;
  out["warnings"] = result.warnings;
  out["relative_degrees"] = result.relative_degrees;
  py::list series;
  for (const TrialRecord& record : records) series.append(Record(record));
  out["time_series"] = series;
  return out;
}

// Raises `failure` in Python with the trials flown as its `result`: a
// Python exception (a law's, or KeyboardInterrupt) as itself, an hbird one
// as hbird.InputError / hbird.Error.
[[noreturn]] void RaiseWithResult(const std::exception_ptr& failure,
                                  PendingPythonError& pending,
                                  const py::dict& partial) {
  const auto attach = [&partial](const py::handle value) {
    if (PyObject_SetAttrString(value.ptr(), "result", partial.ptr()) != 0) {
      PyErr_Clear();  // an exception type without attributes: raised bare
    }
  };
  if (pending.error) {
    py::error_already_set error = *pending.error;
    pending.error.reset();
    attach(error.value());
    throw error;
  }
  try {
    std::rethrow_exception(failure);
  } catch (py::error_already_set& error) {
    attach(error.value());
    throw;
  } catch (const std::exception& error) {
    // By kind (base/error_kinds.h), as the command line's exit code.
    const bool input = dynamic_cast<const InputError*>(&error) != nullptr;
    const py::object type =
        py::module_::import("hbird").attr(input ? "InputError" : "Error");
    const py::object value = type(error.what());
    attach(value);
    PyErr_SetObject(type.ptr(), value.ptr());
    throw py::error_already_set();
  }
}

// Runs the campaign; with `law` (a Python object with reset(model) and
// update(u, e)) instead of the scenario's law. Ctrl-C is looked for after
// every trial; whatever stops the campaign is raised with the trials flown.
py::dict RunCampaignPy(const PyScenario& s, py::object law, bool time_series) {
  LawRegistry registry = *s.registry;
  Scenario scenario = s.scenario;
  auto pending = std::make_shared<PendingPythonError>();
  if (!law.is_none()) {
    CheckPythonLaw(law);  // before trial 1, not after it
    const std::string name =
        "python:" +
        py::str(py::type::of(law).attr("__name__")).cast<std::string>();
    LawInfo info;
    info.name = name;
    info.summary = "a learning law written in Python";
    info.origin = "python";
    // `uses_input_limits = True`: handed the torque authority about hover as
    // its model's input_lower / input_upper, as a built-in law that honours
    // limits is.
    info.uses_input_limits = py::hasattr(law, "uses_input_limits") &&
                             py::bool_(law.attr("uses_input_limits"));
    PyObject* object = law.ptr();  // kept alive by the caller's reference
    info.create = [object, pending](const LawConfig&) {
      return std::unique_ptr<LearningLaw>(
          std::make_unique<PythonLaw>(object, pending));
    };
    if (registry.Find(name) == nullptr) registry.Register(std::move(info));
    scenario.law.name = name;
    scenario.law.settings.clear();
  }
  std::vector<TrialMetrics> trials;
  std::vector<TrialRecord> records;
  CampaignResult result;
  std::exception_ptr failure;
  {
    py::gil_scoped_release release;
    try {
      result = RunCampaign(
          scenario, registry,
          [&](const TrialRecord& record, const TrialMetrics& metrics) {
            trials.push_back(metrics);
            if (time_series) records.push_back(record);
            py::gil_scoped_acquire gil;
            // Not while a law's exception is unwinding (it is reported).
            if (!pending->error && PyErr_CheckSignals() != 0) {
              pending->error.emplace();  // KeyboardInterrupt, usually
              throw PythonRaised(fmt::format(
                  "stopped by a signal after trial {}", metrics.trial));
            }
          });
    } catch (...) {
      failure = std::current_exception();
    }
  }
  if (failure) {
    RaiseWithResult(failure, *pending,
                    ResultDict(scenario.law.name, trials, records, result,
                               /*complete=*/false));
  }
  return ResultDict(scenario.law.name, trials, records, result,
                    /*complete=*/true);
}

}  // namespace
}  // namespace hbird::python

PYBIND11_MODULE(hbird, m) {
  using namespace hbird;
  using namespace hbird::python;
  m.doc() = "hbird: MuJoCo testbench for iterative learning control";
  // The module is this process's command boundary: a MuJoCo error raises
  // (RuntimeError "MuJoCo: ...") instead of exiting the interpreter.
  InstallMujocoMessageHandlers();
  m.attr("__version__") = kVersion;
  m.attr("PLUGIN_ABI_VERSION") = HBIRD_PLUGIN_ABI_VERSION;

  static py::exception<std::runtime_error> error(m, "Error",
                                                 PyExc_RuntimeError);
  static py::exception<std::runtime_error> input_error(m, "InputError",
                                                       error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {  // base/error_kinds.h
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const py::error_already_set&) {
      throw;
    } catch (const py::builtin_exception&) {
      throw;
    } catch (const std::exception& e) {
      PyErr_SetString(error.ptr(), e.what());
    }
  });

  py::class_<PyScenario>(m, "Scenario",
                         "A validated scenario (every default filled in)")
      .def_property_readonly(
          "name", [](const PyScenario& s) { return s.scenario.name; })
      .def_property_readonly(
          "trials", [](const PyScenario& s) { return s.scenario.trials; })
      .def_property_readonly(
          "seed", [](const PyScenario& s) { return s.scenario.seed; })
      .def_property_readonly(
          "law", [](const PyScenario& s) { return s.scenario.law.name; })
      .def_property_readonly(
          "law_settings",
          [](const PyScenario& s) { return s.scenario.law.settings; })
      .def_property_readonly(
          "num_samples",
          [](const PyScenario& s) { return NumSamples(s.scenario); })
      .def_property_readonly(
          "sample_period_s",
          [](const PyScenario& s) { return s.scenario.timing.sample_period_s; })
      .def_property_readonly(
          "plugins", [](const PyScenario& s) { return s.scenario.plugins; })
      .def_property_readonly(
          "laws",
          [](const PyScenario& s) {
            std::vector<std::string> names;
            for (const LawInfo& info : s.registry->laws()) {
              names.push_back(info.name);
            }
            return names;
          },
          "Every law this scenario's registry knows (built-in and plugins)")
      .def("resolved_yaml",
           [](const PyScenario& s) { return EmitResolved(s.scenario); })
      .def("__repr__", [](const PyScenario& s) {
        return "<hbird.Scenario '" + s.scenario.name + "', law " +
               s.scenario.law.name + ", " + std::to_string(s.scenario.trials) +
               " trials>";
      });

  py::class_<LiftedModelHandle>(
      m, "LiftedModel",
      "The controller's lifted model G: y = G u, vectors stacked sample by "
      "sample (element n*m + i is channel i at sample n)")
      .def_property_readonly("num_samples", &LiftedModelHandle::num_samples)
      .def_property_readonly("num_inputs", &LiftedModelHandle::num_inputs)
      .def_property_readonly("num_outputs", &LiftedModelHandle::num_outputs)
      .def_property_readonly("input_size", &LiftedModelHandle::input_size)
      .def_property_readonly("output_size", &LiftedModelHandle::output_size)
      .def_property_readonly("relative_degrees",
                             &LiftedModelHandle::relative_degrees)
      .def_property_readonly(
          "input_lower", &LiftedModelHandle::InputLower,
          "per input channel, N m: the torque limit a law with "
          "uses_input_limits = True is given (-inf otherwise)")
      .def_property_readonly("input_upper", &LiftedModelHandle::InputUpper,
                             "per input channel, N m (+inf without limits)")
      .def("apply", &LiftedModelHandle::ApplyArray, py::arg("u"),
           "G u; u flat (N m,) or by sample (N, m), the result alike")
      .def("adjoint", &LiftedModelHandle::AdjointArray, py::arg("e"),
           "G^T e; e flat (N p,) or by sample (N, p), the result alike")
      .def("dense", &LiftedModelHandle::Dense,
           py::arg("max_bytes") = HBIRD_PLUGIN_MAX_DENSE_MODEL_BYTES,
           "The (N p) x (N m) matrix; raises hbird.Error above max_bytes");

  m.def("load_scenario", &LoadScenario, py::arg("path"),
        py::arg("overrides") = std::vector<std::string>{},
        py::arg("plugins") = std::vector<std::string>{},
        py::arg("allow_plugins") = false,
        "Reads and validates a scenario file; overrides as for --set, "
        "plugins as for --plugin, allow_plugins as for --allow-plugins (the "
        "file's own plugins: are refused without it). Raises "
        "hbird.InputError.");
  m.def("parse_scenario", &ParseScenarioText, py::arg("text"),
        py::arg("source_name") = "<string>.yaml",
        py::arg("overrides") = std::vector<std::string>{},
        py::arg("plugins") = std::vector<std::string>{},
        py::arg("allow_plugins") = false,
        "The same for YAML text (source_name's directory resolves paths)");
  m.def("controller_model", &ControllerModel, py::arg("scenario"),
        "The controller's lifted model of the scenario, as a campaign builds "
        "it");
  m.def("run_campaign", &RunCampaignPy, py::arg("scenario"),
        py::arg("law") = py::none(), py::arg("time_series") = true,
        "Runs the scenario's campaign (with `law`, an object with "
        "reset(model) and update(u, e) -> u, instead of the scenario's law). "
        "Returns a dict of numpy arrays: error_2norm (K x 3, rad), "
        "error_rms_rad, input_2norm, law_gain, saturated_samples, elapsed_s, "
        "and time_series (one dict per trial).");
  m.def(
      "laws",
      [](const std::vector<std::string>& plugins) {
        std::vector<py::dict> out;
        // Held for the loop: laws() refers into it.
        const std::shared_ptr<LawRegistry> registry = RegistryWith(plugins);
        for (const LawInfo& info : registry->laws()) {
          py::dict d;
          d["name"] = info.name;
          d["summary"] = info.summary;
          d["origin"] = info.origin;
          py::list settings;
          for (const SettingSpec& spec : info.settings) {
            py::dict s;
            s["key"] = spec.key;
            s["description"] = spec.description;
            s["default"] = spec.default_value;
            s["per_channel"] = spec.per_channel;
            settings.append(s);
          }
          d["settings"] = settings;
          out.push_back(d);
        }
        return out;
      },
      py::arg("plugins") = std::vector<std::string>{},
      "Every law (built-in and from `plugins`) with its settings");
}
