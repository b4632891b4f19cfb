#include "hbird/laws/plugin_law.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "hbird/base/single_line.h"

namespace hbird {
namespace {

constexpr std::size_t kMessageBytes = 4096;

// The model's operators as C callbacks. hbird's own code; an exception here
// must not unwind through the plugin, so it becomes NaN, which the update
// check then reports.
void ApplyCallback(void* context, const double* u, double* y) {
  const auto* model = static_cast<const LiftedModel*>(context);
  try {
    const Eigen::VectorXd result =
        model->Apply(Eigen::Map<const Eigen::VectorXd>(u, model->input_size()));
    Eigen::Map<Eigen::VectorXd>(y, model->output_size()) = result;
  } catch (...) {
    Eigen::Map<Eigen::VectorXd>(y, model->output_size())
        .setConstant(std::numeric_limits<double>::quiet_NaN());
  }
}

void AdjointCallback(void* context, const double* e, double* v) {
  const auto* model = static_cast<const LiftedModel*>(context);
  try {
    const Eigen::VectorXd result = model->Adjoint(
        Eigen::Map<const Eigen::VectorXd>(e, model->output_size()));
    Eigen::Map<Eigen::VectorXd>(v, model->input_size()) = result;
  } catch (...) {
    Eigen::Map<Eigen::VectorXd>(v, model->input_size())
        .setConstant(std::numeric_limits<double>::quiet_NaN());
  }
}

}  // namespace

PluginLaw::PluginLaw(std::shared_ptr<const PluginLawTable> table,
                     const LawConfig& config)
    : table_(std::move(table)) {
  std::vector<const char*> keys;
  std::vector<const double*> values;
  std::vector<int> sizes;
  for (const auto& [key, numbers] : config.values()) {
    keys.push_back(key.c_str());
    values.push_back(numbers.data());
    sizes.push_back(static_cast<int>(numbers.size()));
  }
  const hbird_law_config c_config{static_cast<int>(keys.size()), keys.data(),
                                  values.data(), sizes.data(),
                                  config.num_channels()};
  std::string error(kMessageBytes, '\0');
  instance_ = table_->callbacks.create(&c_config, error.data(), error.size());
  if (instance_ == nullptr) {
    error = SingleLine(error.c_str());
    if (error.empty()) error = "no reason given";
    // A message already naming its key ("law.settings.k: ...") is kept so
    // the scenario reader can point at that key.
    throw ConfigError(
        error.rfind(config.prefix(), 0) == 0
            ? error
            : fmt::format("{}: plugin law '{}' ({}) rejected its settings: {}",
                          config.prefix(), table_->name, table_->origin,
                          error));
  }
}

PluginLaw::~PluginLaw() {
  if (instance_ != nullptr) table_->callbacks.destroy(instance_);
}

std::string PluginLaw::LawError() const {
  const char* message = table_->callbacks.error_message(instance_);
  const std::string text = SingleLine(message != nullptr ? message : "");
  return text.empty() ? "no reason given" : text;
}

void PluginLaw::Fail(const std::string& what) const {
  throw PluginError(fmt::format("plugin law '{}' ({}): {}", table_->name,
                                table_->origin, what));
}

std::vector<std::string> PluginLaw::Reset(const LiftedModel& model) {
  model_ = &model;
  degrees_ = model.relative_degrees();
  trials_updated_ = 0;
  const double bytes = 8.0 * model.output_size() * model.input_size();
  dense_.resize(0, 0);
  if (table_->callbacks.wants_dense_model != 0 &&
      bytes <= static_cast<double>(HBIRD_PLUGIN_MAX_DENSE_MODEL_BYTES)) {
    dense_ = model.ToDense();
  }
  c_model_ = {model.num_samples(),
              model.num_inputs(),
              model.num_outputs(),
              degrees_.data(),
              const_cast<LiftedModel*>(&model),  // the callbacks only read
              &ApplyCallback,
              &AdjointCallback,
              dense_.size() > 0 ? dense_.data() : nullptr};
  std::string warnings(kMessageBytes, '\0');
  if (table_->callbacks.reset(instance_, &c_model_, warnings.data(),
                              warnings.size()) != 0) {
    Fail("reset failed: " + LawError());
  }
  std::vector<std::string> lines;
  std::string text = warnings.c_str();
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    if (end > start) lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

Eigen::VectorXd PluginLaw::Update(const Eigen::VectorXd& input,
                                  const Eigen::VectorXd& error) {
  if (model_ == nullptr) Fail("update before reset");
  if (input.size() != model_->input_size() ||
      error.size() != model_->output_size()) {
    Fail(fmt::format("update given sizes {} and {}, expected {} and {}",
                     input.size(), error.size(), model_->input_size(),
                     model_->output_size()));
  }
  ++trials_updated_;
  Eigen::VectorXd next(input.size());
  int produced = -1;
  if (table_->callbacks.update(instance_, input.data(),
                               static_cast<int>(input.size()), error.data(),
                               static_cast<int>(error.size()), next.data(),
                               static_cast<int>(next.size()), &produced) != 0) {
    Fail(fmt::format("update after trial {} failed: {}", trials_updated_,
                     LawError()));
  }
  if (produced != next.size()) {
    Fail(fmt::format(
        "update after trial {} returned {} numbers, expected {} (N m)",
        trials_updated_, produced, next.size()));
  }
  for (Eigen::Index i = 0; i < next.size(); ++i) {
    if (!std::isfinite(next[i])) {
      Fail(fmt::format(
          "update after trial {} returned a non-finite value ({}) at element "
          "{} (sample {}, input {})",
          trials_updated_, next[i], i, i / model_->num_inputs(),
          i % model_->num_inputs()));
    }
  }
  return next;
}

LawForm PluginLaw::form() const {
  if (instance_ == nullptr || table_->callbacks.form == nullptr) {
    return LawForm::kOther;
  }
  const int form = table_->callbacks.form(instance_);
  if (form == HBIRD_LAW_FORM_FIXED_LINEAR) return LawForm::kFixedLinear;
  if (form == HBIRD_LAW_FORM_OTHER) return LawForm::kOther;
  Fail(
      fmt::format("form returned {}, expected HBIRD_LAW_FORM_OTHER ({}) or "
                  "HBIRD_LAW_FORM_FIXED_LINEAR ({})",
                  form, HBIRD_LAW_FORM_OTHER, HBIRD_LAW_FORM_FIXED_LINEAR));
}

double PluginLaw::last_gain() const {
  if (instance_ == nullptr || table_->callbacks.last_gain == nullptr) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return table_->callbacks.last_gain(instance_);
}

}  // namespace hbird
