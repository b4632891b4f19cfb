// Reads the section of a scenario file that a command adds to it (fit:,
// sweep:): numbers and keys checked one by one, each problem one line
// "FILE:LINE:COL: key.path: expected ...". The scenario's own keys go
// through yaml_context.h; these sections are read after it, from the same
// document.
#ifndef HBIRD_SCENARIO_SECTION_READER_H_
#define HBIRD_SCENARIO_SECTION_READER_H_

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <vector>

namespace hbird {

class SectionReader {
 public:
  explicit SectionReader(std::string file) : file_(std::move(file)) {}

  // Throws ScenarioError "FILE[:LINE:COL]: path: message".
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& path,
                         const std::string& message) const;

  // A finite number.
  double Number(const YAML::Node& node, const std::string& path) const;

  // A list of exactly `count` finite numbers ([a, b] or [a, b, n]).
  std::vector<double> Numbers(const YAML::Node& node, const std::string& path,
                              std::size_t count) const;

  // A whole number in [low, high].
  int Integer(const YAML::Node& node, const std::string& path, long long low,
              long long high) const;

  // A map whose keys are all in `keys`.
  void CheckKeys(const YAML::Node& map, const std::string& path,
                 const std::vector<std::string>& keys) const;

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace hbird

#endif  // HBIRD_SCENARIO_SECTION_READER_H_
