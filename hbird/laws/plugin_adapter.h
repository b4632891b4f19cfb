// Header-only C++ side of the plugin boundary (plugin_abi.h): write an
// ordinary LearningLaw subclass, exactly as a built-in law is written, and
// export it from a shared library with one line:
//
//   class MyLaw final : public hbird::LearningLaw {
//    public:
//     explicit MyLaw(const hbird::LawConfig& config);
//     // name, summary, settings (with their choices), aliases
//     static hbird::LawDescription Info();
//     std::vector<std::string> Reset(const hbird::LiftedModel& g) override;
//     Eigen::VectorXd Update(const Eigen::VectorXd& u,
//                            const Eigen::VectorXd& e) override;
//     // Only if exactly true: u + L e with one L for every trial.
//     hbird::LawForm form() const override { return LawForm::kFixedLinear; }
//   };
//   HBIRD_EXPORT_LAWS(MyLaw)   // several: HBIRD_EXPORT_LAWS(A, B)
//
// Everything Info() says crosses the boundary (a choice setting's words, the
// aliases), so the law reads in `hbird laws` and in scenarios exactly as a
// built-in one. form() is asked per instance; kVaryingGain becomes "other"
// (FrozenAtLastGain does not cross the boundary). Optional static member:
// `static constexpr bool kWantsDenseModel = true` (G::ToDense() then reads
// the matrix hbird hands over instead of building it from products).
// Every exception is caught here and becomes the law's error message; none
// crosses into hbird. Link the plugin with hbird::laws (for LawConfig).
#ifndef HBIRD_LAWS_PLUGIN_ADAPTER_H_
#define HBIRD_LAWS_PLUGIN_ADAPTER_H_

#include <Eigen/Dense>
#include <algorithm>
#include <cstring>
#include <exception>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hbird/ilc/lifted_model.h"
#include "hbird/laws/law_config.h"
#include "hbird/laws/law_description.h"
#include "hbird/laws/learning_law.h"
#include "hbird/laws/plugin_abi.h"

namespace hbird::plugin {

// G as hbird handed it over: the operators call back into hbird.
class BorrowedLiftedModel final : public LiftedModel {
 public:
  explicit BorrowedLiftedModel(const hbird_lifted_model& model)
      : model_(model),
        degrees_(model.relative_degrees,
                 model.relative_degrees + model.num_outputs) {}

  int num_samples() const override { return model_.num_samples; }
  int num_inputs() const override { return model_.num_inputs; }
  int num_outputs() const override { return model_.num_outputs; }
  const std::vector<int>& relative_degrees() const override { return degrees_; }
  Eigen::VectorXd Apply(const Eigen::VectorXd& u) const override {
    CheckSize(u, input_size(), "Apply");
    Eigen::VectorXd y(output_size());
    model_.apply(model_.context, u.data(), y.data());
    return y;
  }
  Eigen::VectorXd Adjoint(const Eigen::VectorXd& e) const override {
    CheckSize(e, output_size(), "Adjoint");
    Eigen::VectorXd v(input_size());
    model_.adjoint(model_.context, e.data(), v.data());
    return v;
  }
  // hbird's matrix when it gave one, else built column by column.
  Eigen::MatrixXd ToDense() const override {
    if (model_.dense_column_major != nullptr) {
      return Eigen::Map<const Eigen::MatrixXd>(model_.dense_column_major,
                                               output_size(), input_size());
    }
    Eigen::MatrixXd g(output_size(), input_size());
    for (int j = 0; j < input_size(); ++j) {
      g.col(j) = Apply(Eigen::VectorXd::Unit(input_size(), j));
    }
    return g;
  }
  bool has_dense() const { return model_.dense_column_major != nullptr; }

 private:
  static void CheckSize(const Eigen::VectorXd& v, int size, const char* what) {
    if (v.size() != size) {
      throw std::invalid_argument(std::string("G.") + what + ": got " +
                                  std::to_string(v.size()) +
                                  " numbers, expected " + std::to_string(size));
    }
  }

  hbird_lifted_model model_;
  std::vector<int> degrees_;
};

template <typename T>
constexpr bool WantsDenseModel() {
  if constexpr (requires { T::kWantsDenseModel; }) {
    return T::kWantsDenseModel;
  } else {
    return false;
  }
}

inline void CopyText(const std::string& text, char* buffer, size_t size) {
  if (buffer == nullptr || size == 0) return;
  const size_t count = std::min(text.size(), size - 1);
  std::memcpy(buffer, text.data(), count);
  buffer[count] = '\0';
}

template <typename T>
struct Instance {
  std::unique_ptr<T> law;
  std::unique_ptr<BorrowedLiftedModel> model;
  std::string error;
};

// The C table of law T, built once and kept for the library's lifetime.
template <typename T>
class LawTable {
 public:
  static const hbird_law& Get() {
    static const LawTable table;
    return table.law_;
  }

 private:
  LawTable() : description_(T::Info()) {
    // Pointers into description_, which never changes after this.
    choices_.resize(description_.settings.size());
    for (std::size_t i = 0; i < description_.settings.size(); ++i) {
      const SettingSpec& spec = description_.settings[i];
      for (const std::string& word : spec.choices) {
        choices_[i].push_back(word.c_str());
      }
      hbird_law_setting setting;
      hbird_default_setting(&setting);
      setting.key = spec.key.c_str();
      setting.description = spec.description.c_str();
      setting.default_values = spec.default_value.data();
      setting.num_default_values = static_cast<int>(spec.default_value.size());
      setting.min_exclusive = spec.min_exclusive;
      setting.per_channel = spec.per_channel ? 1 : 0;
      setting.choices = choices_[i].data();
      setting.num_choices = static_cast<int>(choices_[i].size());
      settings_.push_back(setting);
    }
    for (const std::string& alias : description_.aliases) {
      aliases_.push_back(alias.c_str());
    }
    hbird_default_law(&law_);
    law_.name = description_.name.c_str();
    law_.summary = description_.summary.c_str();
    law_.settings = settings_.data();
    law_.num_settings = static_cast<int>(settings_.size());
    law_.wants_dense_model = WantsDenseModel<T>() ? 1 : 0;
    law_.aliases = aliases_.data();
    law_.num_aliases = static_cast<int>(aliases_.size());
    law_.create = &Create;
    law_.reset = &Reset;
    law_.update = &Update;
    law_.last_gain = &LastGain;
    law_.error_message = &ErrorMessage;
    law_.destroy = &Destroy;
    law_.form = &Form;
  }

  static void* Create(const hbird_law_config* config, char* error,
                      size_t error_size) noexcept {
    try {
      std::map<std::string, std::vector<double>> values;
      for (int i = 0; i < config->num_settings; ++i) {
        values[config->keys[i]].assign(config->values[i],
                                       config->values[i] + config->sizes[i]);
      }
      const LawConfig law_config(T::Info().settings, values,
                                 config->num_channels);
      auto instance = std::make_unique<Instance<T>>();
      instance->law = std::make_unique<T>(law_config);
      return instance.release();
    } catch (const std::exception& e) {
      CopyText(e.what(), error, error_size);
    } catch (...) {
      CopyText("unknown exception in create", error, error_size);
    }
    return nullptr;
  }

  static int Reset(void* handle, const hbird_lifted_model* model,
                   char* warnings, size_t warnings_size) noexcept {
    auto* instance = static_cast<Instance<T>*>(handle);
    try {
      instance->model = std::make_unique<BorrowedLiftedModel>(*model);
      std::string joined;
      for (const std::string& w : instance->law->Reset(*instance->model)) {
        joined += (joined.empty() ? "" : "\n") + w;
      }
      CopyText(joined, warnings, warnings_size);
      return 0;
    } catch (const std::exception& e) {
      instance->error = e.what();
    } catch (...) {
      instance->error = "unknown exception in reset";
    }
    return 1;
  }

  static int Update(void* handle, const double* input, int input_size,
                    const double* error, int error_size, double* next_input,
                    int next_input_capacity, int* next_input_size) noexcept {
    auto* instance = static_cast<Instance<T>*>(handle);
    try {
      const Eigen::VectorXd u =
          Eigen::Map<const Eigen::VectorXd>(input, input_size);
      const Eigen::VectorXd e =
          Eigen::Map<const Eigen::VectorXd>(error, error_size);
      const Eigen::VectorXd next = instance->law->Update(u, e);
      *next_input_size = static_cast<int>(next.size());
      if (next.size() <= next_input_capacity) {
        std::copy(next.data(), next.data() + next.size(), next_input);
      }
      return 0;
    } catch (const std::exception& e) {
      instance->error = e.what();
    } catch (...) {
      instance->error = "unknown exception in update";
    }
    return 1;
  }

  static double LastGain(void* handle) noexcept {
    return static_cast<Instance<T>*>(handle)->law->last_gain();
  }
  static int Form(void* handle) noexcept {
    try {
      return static_cast<Instance<T>*>(handle)->law->form() ==
                     LawForm::kFixedLinear
                 ? HBIRD_LAW_FORM_FIXED_LINEAR
                 : HBIRD_LAW_FORM_OTHER;
    } catch (...) {
      return HBIRD_LAW_FORM_OTHER;  // the safe answer: no u + L e prediction
    }
  }
  static const char* ErrorMessage(void* handle) noexcept {
    return static_cast<Instance<T>*>(handle)->error.c_str();
  }
  static void Destroy(void* handle) noexcept {
    delete static_cast<Instance<T>*>(handle);
  }

  LawDescription description_;
  std::vector<std::vector<const char*>> choices_;  // per setting
  std::vector<hbird_law_setting> settings_;
  std::vector<const char*> aliases_;
  hbird_law law_{};
};

template <typename... Laws>
int RegisterLaws(const hbird_law_registrar* registrar) noexcept {
  try {
    int status = 0;
    ((status = status != 0 ? status
                           : hbird_add_law(registrar, &LawTable<Laws>::Get())),
     ...);
    return status;
  } catch (const std::exception& e) {
    registrar->fail(registrar->context, e.what());
  } catch (...) {
    registrar->fail(registrar->context, "unknown exception in registration");
  }
  return 1;
}

}  // namespace hbird::plugin

// Defines the plugin's exported registration function for these law classes.
#define HBIRD_EXPORT_LAWS(...)                                    \
  extern "C" HBIRD_PLUGIN_EXPORT int hbird_register_laws(         \
      const hbird_law_registrar* registrar) {                     \
    return ::hbird::plugin::RegisterLaws<__VA_ARGS__>(registrar); \
  }

#endif  // HBIRD_LAWS_PLUGIN_ADAPTER_H_
