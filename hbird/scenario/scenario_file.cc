#include "hbird/scenario/scenario_file.h"

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <sstream>

#include "hbird/base/text_file.h"
#include "hbird/laws/law_registry.h"
#include "hbird/scenario/scenario_events.h"
#include "hbird/scenario/scenario_reader.h"
#include "hbird/scenario/yaml_context.h"
#include "hbird/scenario/yaml_scalars.h"

namespace hbird {
namespace {

// Where each document of a YAML stream starts, from the parser's events.
class DocumentStarts : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    marks.push_back(mark);
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

  std::vector<YAML::Mark> marks;
};

// The first document of `yaml_text`; throws if there is more than one.
// Not YAML::LoadAll: in yaml-cpp 0.7 it never returns on some malformed
// streams (a lone ","), whose parser keeps reporting a document without
// reading on. A document that starts where the last one did ends the count.
YAML::Node LoadOneDocument(const std::string& yaml_text,
                           const std::string& source_name) {
  constexpr int kMostDocumentsCounted = 100;
  std::istringstream stream(yaml_text);
  YAML::Parser parser(stream);
  DocumentStarts starts;
  int documents = 0;
  while (documents < kMostDocumentsCounted &&
         parser.HandleNextDocument(starts)) {
    ++documents;
    const std::size_t n = starts.marks.size();
    if (n >= 2 && starts.marks[n - 1].pos == starts.marks[n - 2].pos) {
      const YAML::Mark& mark = starts.marks.back();
      throw ScenarioError(fmt::format(
          "{}:{}:{}: YAML syntax error: no document can be read from here",
          source_name, mark.line + 1, mark.column + 1));
    }
  }
  if (documents > 1) {
    const YAML::Mark& mark = starts.marks[1];
    throw ScenarioError(
        fmt::format("{}:{}:{}: expected one YAML document, got {}{}",
                    source_name, mark.line + 1, mark.column + 1, documents,
                    documents == kMostDocumentsCounted ? " or more" : ""));
  }
  return documents == 0 ? YAML::Node() : YAML::Load(yaml_text);
}

}  // namespace

Scenario ParseScenario(const std::string& yaml_text,
                       const std::string& source_name, LawRegistry& registry,
                       const std::vector<std::string>& overrides,
                       const std::vector<std::string>& labels) {
  YAML::Node root;
  try {
    root = LoadOneDocument(yaml_text, source_name);
  } catch (const YAML::ParserException& error) {
    throw ScenarioError(fmt::format("{}:{}:{}: YAML syntax error: {}",
                                    source_name, error.mark.line + 1,
                                    error.mark.column + 1, error.msg));
  } catch (const YAML::Exception& error) {
    throw ScenarioError(
        fmt::format("{}: YAML syntax error: {}", source_name, error.msg));
  }
  if (!root.IsMap()) {
    const YAML::Mark mark = root.Mark();
    throw ScenarioError(fmt::format(
        "{}:{}:{}: expected a map of scenario settings, got {}", source_name,
        mark.is_null() ? 1 : mark.line + 1,
        mark.is_null() ? 1 : mark.column + 1,
        root.IsNull() ? std::string("an empty document") : Describe(root)));
  }
  const auto label = [&](std::size_t i) {
    return i < labels.size() ? labels[i] : std::string();
  };
  std::vector<std::string> notes;
  try {
    notes = ApplyOverrides(root, overrides, registry);
  } catch (const ScenarioError& error) {
    // "--set A: why" -> "LABEL: why" for an assignment with a label.
    const std::string what = error.what();
    for (std::size_t i = 0; i < overrides.size(); ++i) {
      const std::string prefix = "--set " + overrides[i] + ": ";
      if (!label(i).empty() && what.starts_with(prefix)) {
        throw ScenarioError(label(i) + ": " + what.substr(prefix.size()));
      }
    }
    throw;
  }
  std::vector<OverrideOrigin> origins;
  for (std::size_t i = 0; i < overrides.size(); ++i) {
    origins.push_back({OverridePath(overrides[i]), overrides[i], label(i)});
  }
  Scenario scenario =
      ReadScenario(ErrorContext(source_name, std::move(origins)), root,
                   source_name, registry, &registry);
  scenario.notes.lines.insert(scenario.notes.lines.begin(), notes.begin(),
                              notes.end());
  CheckEvents(scenario, registry);
  // A run writes the resolved scenario beside its results and must be able
  // to read it back: every default listed, strings escaped, it can be
  // several times the file.
  const std::size_t resolved = EmitResolved(scenario).size();
  if (resolved > kMaxScenarioFileBytes) {
    throw ScenarioError(fmt::format(
        "{}: expected a scenario whose resolved form (the scenario.yaml a "
        "run writes) is at most {} bytes, the most hbird reads, got {} bytes "
        "(fewer reference terms, events or shorter texts)",
        source_name, kMaxScenarioFileBytes, resolved));
  }
  return scenario;
}

Scenario LoadScenarioFile(const std::string& path, LawRegistry& registry,
                          const std::vector<std::string>& overrides) {
  std::string text;
  try {
    text = ReadTextFile(path, kMaxScenarioFileBytes, "scenario file");
  } catch (const TextFileError& error) {
    throw ScenarioError(error.what());
  }
  return ParseScenario(text, path, registry, overrides);
}

}  // namespace hbird
