// libFuzzer target for the scenario parser and `--set` (scripts/fuzz.sh).
//
// An input is a scenario file whose lines starting with "#--set " are taken
// out as override assignments (at most kMaxOverrides, in order); every other
// line is the YAML document. So each shipped scenario is a seed as it is, and
// the fuzzer can grow overrides by inserting such lines.
//
// The parser may reject an input only with a ScenarioError. Any other
// exception, a crash or a sanitizer report is a finding. An accepted scenario
// must also survive its own resolved form: EmitResolved, parsed again, gives
// the same text (the resolved file is what `hbird run` writes and accepts).
//
// Nothing is written: the source name puts the input in the shipped
// scenarios/ directory (given at build time), so the default model file
// resolves to the real models/hummingbird_stand.xml and the parser's
// existence check (a stat) succeeds.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "hbird/laws/law_registry.h"
#include "hbird/scenario/scenario_file.h"

namespace {

constexpr std::string_view kOverridePrefix = "#--set ";
constexpr std::size_t kMaxOverrides = 4;
// Large inputs only slow the fuzzer down; real scenarios are a few KB.
constexpr std::size_t kMaxInputBytes = 64 * 1024;

struct FuzzInput {
  std::string yaml;
  std::vector<std::string> overrides;
};

FuzzInput Split(std::string_view bytes) {
  FuzzInput input;
  while (!bytes.empty()) {
    const std::size_t end = bytes.find('\n');
    const std::string_view line =
        bytes.substr(0, end == std::string_view::npos ? bytes.size() : end + 1);
    bytes.remove_prefix(line.size());
    if (line.starts_with(kOverridePrefix) &&
        input.overrides.size() < kMaxOverrides) {
      std::string_view assignment = line.substr(kOverridePrefix.size());
      if (assignment.ends_with('\n')) assignment.remove_suffix(1);
      input.overrides.emplace_back(assignment);
    } else {
      input.yaml += line;
    }
  }
  return input;
}

[[noreturn]] void Finding(const char* stage, const char* what) {
  std::fprintf(stderr, "scenario_fuzzer: %s threw a non-ScenarioError: %s\n",
               stage, what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  if (size > kMaxInputBytes) return -1;  // not added to the corpus
  const FuzzInput input =
      Split(std::string_view(reinterpret_cast<const char*>(data), size));
  const std::string source = HBIRD_FUZZ_SCENARIO_DIR "/fuzz_input.yaml";
  // A registry without consent (plugin_consent.h): an input's `plugins:`
  // is refused before any library is opened, so the fuzzer exercises that
  // refusal instead of opening whatever file an input names.
  hbird::LawRegistry registry = hbird::LawRegistry::Builtin();

  std::string resolved;
  try {
    const hbird::Scenario scenario =
        hbird::ParseScenario(input.yaml, source, registry, input.overrides);
    resolved = hbird::EmitResolved(scenario);
  } catch (const hbird::ScenarioError&) {
    return 0;  // rejected with a message: the expected outcome for most inputs
  } catch (const std::exception& error) {
    Finding("ParseScenario", error.what());
  } catch (...) {
    Finding("ParseScenario", "(not a std::exception)");
  }

  std::string again;
  try {
    again =
        hbird::EmitResolved(hbird::ParseScenario(resolved, source, registry));
  } catch (const std::exception& error) {
    std::fprintf(stderr,
                 "scenario_fuzzer: the resolved scenario was rejected: %s\n"
                 "--- resolved ---\n%s",
                 error.what(), resolved.c_str());
    std::abort();
  }
  if (again != resolved) {
    std::fprintf(stderr,
                 "scenario_fuzzer: the resolved scenario does not round-trip\n"
                 "--- first ---\n%s--- second ---\n%s",
                 resolved.c_str(), again.c_str());
    std::abort();
  }
  return 0;
}
