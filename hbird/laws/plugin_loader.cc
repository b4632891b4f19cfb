#include "hbird/laws/plugin_loader.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <utility>
#include <vector>

#include "hbird/base/sha256.h"
#include "hbird/laws/plugin_abi.h"
#include "hbird/laws/plugin_abi_v1.h"
#include "hbird/laws/plugin_law.h"
#include "hbird/laws/shared_library.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;

// The smallest tables a version-2 plugin can hand over: every later
// version only appends fields.
constexpr std::size_t kLawSizeV2 =
    offsetof(hbird_law, form) + sizeof(hbird_law::form);
constexpr std::size_t kSettingSizeV2 =
    offsetof(hbird_law_setting, num_choices) +
    sizeof(hbird_law_setting::num_choices);

std::string Text(const char* text) { return text != nullptr ? text : ""; }

bool IsWord(const std::string& text) {
  return !text.empty() && text.find_first_of(" \t\n\r") == std::string::npos;
}

// The words of a C array of `count` strings (what: "alias", "choice").
std::vector<std::string> Words(const char* const* texts, int count,
                               const std::string& what,
                               const std::string& where) {
  if (count < 0 || (count > 0 && texts == nullptr)) {
    throw ConfigError(fmt::format("{}: invalid {} list", where, what));
  }
  std::vector<std::string> words;
  for (int i = 0; i < count; ++i) {
    const std::string word = Text(texts[i]);
    if (!IsWord(word)) {
      throw ConfigError(fmt::format("{}: {} {} is empty or has spaces ('{}')",
                                    where, what, i, word));
    }
    if (std::find(words.begin(), words.end(), word) != words.end()) {
      throw ConfigError(
          fmt::format("{}: {} '{}' is given twice", where, what, word));
    }
    words.push_back(word);
  }
  return words;
}

// A struct the plugin filled, read as hbird's current one: hbird's defaults,
// then the first struct_size bytes of the plugin's (its version's fields).
template <typename Struct>
Struct OverDefaults(const void* plugin_struct, std::size_t plugin_size,
                    void (*fill_defaults)(Struct*)) {
  Struct out;
  fill_defaults(&out);
  std::memcpy(&out, plugin_struct, std::min(plugin_size, sizeof out));
  out.struct_size = sizeof out;
  return out;
}

std::size_t StructSize(const void* plugin_struct) {
  std::size_t size = 0;
  std::memcpy(&size, plugin_struct, sizeof size);
  return size;
}

SettingSpec SpecFromSetting(const hbird_law_setting& s, int index,
                            const std::string& law_where) {
  const std::string key = Text(s.key);
  if (!IsWord(key) || s.num_default_values < 0 || s.num_default_values > 1 ||
      (s.num_default_values == 1 && s.default_values == nullptr)) {
    throw ConfigError(
        fmt::format("{}: setting {} needs a key and at most one default value",
                    law_where, index));
  }
  SettingSpec spec;
  spec.key = key;
  spec.description = Text(s.description);
  spec.default_value.assign(s.default_values,
                            s.default_values + s.num_default_values);
  spec.min_exclusive = s.min_exclusive;
  spec.per_channel = s.per_channel != 0;
  const std::string where = fmt::format("{}: setting '{}'", law_where, key);
  spec.choices = Words(s.choices, s.num_choices, "choice", where);
  if (!spec.choices.empty()) {
    if (spec.per_channel) {
      throw ConfigError(where + ": a choice cannot be per channel");
    }
    if (!spec.default_value.empty()) {
      const double index_value = spec.default_value[0];
      if (!(index_value >= 0 &&
            index_value < static_cast<double>(spec.choices.size()) &&
            index_value == std::floor(index_value))) {
        throw ConfigError(fmt::format(
            "{}: default {} is not the index of one of its {} choices", where,
            index_value, spec.choices.size()));
      }
    }
  }
  return spec;
}

// A version-2 (or later, read as far as hbird knows) table as hbird's own,
// with its settings as specs. Throws ConfigError without the file's name.
hbird_law ReadTable(const hbird_law* plugin_law,
                    std::vector<SettingSpec>* specs) {
  const std::size_t size = StructSize(plugin_law);
  if (size < kLawSizeV2) {
    throw ConfigError(fmt::format(
        "a law table has struct_size {}, expected at least {} (start it "
        "from hbird_default_law)",
        size, kLawSizeV2));
  }
  hbird_law law = OverDefaults(plugin_law, size, &hbird_default_law);
  const std::string where = fmt::format("law '{}'", Text(law.name));
  if (law.num_settings < 0 || (law.num_settings > 0 && !law.settings)) {
    throw ConfigError(where + " has an invalid settings table");
  }
  const auto* bytes = reinterpret_cast<const unsigned char*>(law.settings);
  const std::size_t stride = law.num_settings > 0 ? StructSize(bytes) : 0;
  if (law.num_settings > 0 && stride < kSettingSizeV2) {
    throw ConfigError(fmt::format(
        "{}: setting 0 has struct_size {}, expected at least {} (start it "
        "from hbird_default_setting)",
        where, stride, kSettingSizeV2));
  }
  for (int i = 0; i < law.num_settings; ++i) {
    const unsigned char* element = bytes + i * stride;
    if (StructSize(element) != stride) {
      throw ConfigError(fmt::format(
          "{}: setting {} has struct_size {}, setting 0 has {} (one array, "
          "one struct)",
          where, i, StructSize(element), stride));
    }
    specs->push_back(SpecFromSetting(
        OverDefaults(element, stride, &hbird_default_setting), i, where));
  }
  law.settings = nullptr;  // read: specs holds them
  return law;
}

// A version-1 table as a version-2 one: no aliases, no choices, form other
// (version 1 could not declare one, so it is never predicted as u + L e).
hbird_law ReadTableV1(const plugin_abi_v1::Law* v1,
                      std::vector<SettingSpec>* specs) {
  hbird_law law;
  hbird_default_law(&law);
  law.name = v1->name;
  law.summary = v1->summary;
  law.wants_dense_model = v1->wants_dense_model;
  law.create = v1->create;
  law.reset = v1->reset;
  law.update = v1->update;
  law.last_gain = v1->last_gain;
  law.error_message = v1->error_message;
  law.destroy = v1->destroy;
  const std::string where = fmt::format("law '{}'", Text(law.name));
  if (v1->num_settings < 0 || (v1->num_settings > 0 && !v1->settings)) {
    throw ConfigError(where + " has an invalid settings table");
  }
  for (int i = 0; i < v1->num_settings; ++i) {
    const plugin_abi_v1::Setting& old = v1->settings[i];
    hbird_law_setting s;
    hbird_default_setting(&s);
    s.key = old.key;
    s.description = old.description;
    s.default_values = old.default_values;
    s.num_default_values = old.num_default_values;
    s.min_exclusive = old.min_exclusive;
    s.per_channel = old.per_channel;
    specs->push_back(SpecFromSetting(s, i, where));
  }
  return law;
}

// One law as hbird keeps it, read while hbird_add_law runs (a plugin may
// build its table on the stack).
struct AddedLaw {
  LawInfo info;  // without create, until the library is known
  hbird_law callbacks{};
};

// What the registration callbacks collect, before anything is registered.
struct Registration {
  std::vector<AddedLaw> laws;
  std::vector<std::string> errors;
};

AddedLaw ReadLaw(int plugin_abi_version, const hbird_law* law) {
  if (law == nullptr) throw ConfigError("added a null law table");
  AddedLaw added;
  added.callbacks =
      plugin_abi_version == 1
          ? ReadTableV1(reinterpret_cast<const plugin_abi_v1::Law*>(law),
                        &added.info.settings)
          : ReadTable(law, &added.info.settings);
  hbird_law& table = added.callbacks;
  const std::string name = Text(table.name);
  if (!IsWord(name)) {
    throw ConfigError(
        fmt::format("a law has an empty name or one with spaces ('{}')", name));
  }
  std::vector<std::string> missing;
  if (table.create == nullptr) missing.push_back("create");
  if (table.reset == nullptr) missing.push_back("reset");
  if (table.update == nullptr) missing.push_back("update");
  if (table.error_message == nullptr) missing.push_back("error_message");
  if (table.destroy == nullptr) missing.push_back("destroy");
  if (!missing.empty()) {
    throw ConfigError(fmt::format("law '{}' has no {} callback", name,
                                  fmt::join(missing, ", ")));
  }
  added.info.name = name;
  added.info.summary = Text(table.summary);
  added.info.aliases = Words(table.aliases, table.num_aliases, "alias",
                             fmt::format("law '{}'", name));
  if (std::find(added.info.aliases.begin(), added.info.aliases.end(), name) !=
      added.info.aliases.end()) {
    throw ConfigError(
        fmt::format("law '{}' has its own name as an alias", name));
  }
  // Copied: none of the plugin's strings is read after this call.
  table.name = table.summary = nullptr;
  table.aliases = nullptr;
  table.num_aliases = 0;
  return added;
}

int AddLaw(void* context, int plugin_abi_version, const hbird_law* law) {
  auto* registration = static_cast<Registration*>(context);
  // Called from the plugin's C code: nothing may unwind through it.
  try {
    if (plugin_abi_version < 1 ||
        plugin_abi_version > HBIRD_PLUGIN_ABI_VERSION) {
      throw ConfigError(fmt::format(
          "built for plugin ABI version {}, but this hbird loads versions 1 "
          "to {} (build the plugin against this hbird's plugin_abi.h)",
          plugin_abi_version, HBIRD_PLUGIN_ABI_VERSION));
    }
    registration->laws.push_back(ReadLaw(plugin_abi_version, law));
    return 0;
  } catch (const std::exception& error) {
    registration->errors.push_back(error.what());
  } catch (...) {
    registration->errors.push_back("unreadable law table");
  }
  return 1;
}

void Fail(void* context, const char* message) {
  auto* registration = static_cast<Registration*>(context);
  try {
    registration->errors.push_back("registration failed: " + Text(message));
  } catch (...) {
  }
}

// The law's create makes a PluginLaw holding the library.
LawInfo Finish(AddedLaw added, const std::string& path,
               const std::shared_ptr<const SharedLibrary>& library) {
  auto table = std::make_shared<PluginLawTable>();
  table->callbacks = added.callbacks;
  table->name = added.info.name;
  table->origin = path;
  table->library = library;
  std::shared_ptr<const PluginLawTable> shared = std::move(table);
  added.info.create = [shared](const LawConfig& config) {
    return std::unique_ptr<LearningLaw>(
        std::make_unique<PluginLaw>(shared, config));
  };
  return std::move(added.info);
}

}  // namespace

void LoadLawPlugin(const std::string& path_text, LawRegistry& registry) {
  const std::string path =
      fs::absolute(fs::path(path_text)).lexically_normal().string();
  if (registry.FindPlugin(path) != nullptr) return;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) {
    throw ConfigError(fmt::format("{}: plugin file not found", path));
  }
  if (!fs::is_regular_file(status)) {
    throw ConfigError(fmt::format("{}: a plugin must be a file", path));
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in) {
    throw ConfigError(fmt::format("{}: cannot read plugin file", path));
  }
  PluginRecord record{path, Sha256Hex(bytes.str()), {}};

  auto library = std::make_shared<const SharedLibrary>(path);
  // dlsym returns an object pointer; copy its bits into the function
  // pointer (POSIX guarantees they are the same size).
  void* symbol = library->Symbol(HBIRD_PLUGIN_REGISTER_SYMBOL);
  hbird_register_laws_function register_laws = nullptr;
  std::memcpy(&register_laws, &symbol, sizeof register_laws);
  if (register_laws == nullptr) {
    throw ConfigError(
        fmt::format("{}: no {} function: not an hbird law plugin (see "
                    "hbird/laws/plugin_abi.h)",
                    path, HBIRD_PLUGIN_REGISTER_SYMBOL));
  }
  Registration registration;
  const hbird_law_registrar registrar{HBIRD_PLUGIN_ABI_VERSION, &registration,
                                      &AddLaw, &Fail};
  const int result = register_laws(&registrar);
  if (!registration.errors.empty()) {
    throw ConfigError(fmt::format("{}: {}", path, registration.errors[0]));
  }
  if (result != 0) {
    throw ConfigError(fmt::format("{}: {} returned {} (registration failed)",
                                  path, HBIRD_PLUGIN_REGISTER_SYMBOL, result));
  }
  if (registration.laws.empty()) {
    throw ConfigError(fmt::format("{}: the plugin registers no laws", path));
  }
  std::vector<LawInfo> laws;
  for (AddedLaw& law : registration.laws) {
    laws.push_back(Finish(std::move(law), path, library));
  }
  registry.RegisterPlugin(std::move(record), std::move(laws));
}

}  // namespace hbird
