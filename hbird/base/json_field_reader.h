// Checked reads of the fields of a JSON file hbird wrote and reads back
// (a rig's learning state, an identified model): every problem is one
// `Error` naming the file and the key. Header-only and not installed: it
// needs nlohmann_json, which only the parts that read such files link.
#ifndef HBIRD_BASE_JSON_FIELD_READER_H_
#define HBIRD_BASE_JSON_FIELD_READER_H_

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace hbird {

// `JsonType`: nlohmann::json or nlohmann::ordered_json, as the file's
// reader parses it.
template <typename Error, typename JsonType = nlohmann::json>
class JsonFieldReader {
 public:
  using Json = JsonType;

  // `source` (the file's name in messages) must outlive the reader.
  explicit JsonFieldReader(const std::string& source) : source_(source) {}

  [[noreturn]] void Fail(const std::string& key,
                         const std::string& what) const {
    throw Error(fmt::format("{}: {}: {}", source_, key, what));
  }

  // object[key]; `where` prefixes the key in the message (e.g. "trials[2].").
  const Json& Member(const Json& object, const std::string& key,
                     const std::string& where = "") const {
    const auto it = object.find(key);
    if (it == object.end()) Fail(where + key, "missing");
    return *it;
  }

  int Integer(const Json& value, const std::string& key, int min,
              int max) const {
    if (value.is_number_unsigned()) {
      const std::uint64_t v = value.template get<std::uint64_t>();
      if (min <= 0 || v >= static_cast<std::uint64_t>(min)) {
        if (max >= 0 && v <= static_cast<std::uint64_t>(max)) {
          return static_cast<int>(v);
        }
      }
    } else if (value.is_number_integer()) {
      const std::int64_t v = value.template get<std::int64_t>();
      if (v >= min && v <= max) return static_cast<int>(v);
    }
    Fail(key, fmt::format("expected an integer in [{}, {}]", min, max));
  }

  double Number(const Json& value, const std::string& key) const {
    if (!value.is_number()) Fail(key, "expected a number");
    const double number = value.template get<double>();
    if (!std::isfinite(number)) Fail(key, "expected a finite number");
    return number;
  }

 private:
  const std::string& source_;
};

}  // namespace hbird

#endif  // HBIRD_BASE_JSON_FIELD_READER_H_
