// libFuzzer target for the files of the rig bridge (scripts/fuzz.sh): rig
// logs, input files and learning states, the files `hbird learn` and
// `hbird replay` read from a rig or from a colleague.
//
// An input's first line chooses the reader: "#log ROWS", "#input ROWS" or
// "#state" (ROWS, 1..64, the rows asked for at a 0.01 s sample period);
// the rest is the file's text. So a real log or state, with that line put
// in front, is a seed as it is.
//
// A reader may reject an input only with its own one-line error (CsvError,
// LearningStateError). Any other exception, a crash or a sanitizer report
// is a finding. What is accepted must be what the checks promise: the rows
// asked for, finite numbers, a state whose fields agree (trial count and
// history, sizes and num_samples, norms and errors); and a state must
// survive its own written form (formatted, parsed again: the same text).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include "hbird/base/numeric_csv.h"
#include "hbird/rig/learning_state.h"
#include "hbird/rig/rig_files.h"

namespace {

constexpr std::size_t kMaxInputBytes = 64 * 1024;
constexpr double kSamplePeriodS = 0.01;

[[noreturn]] void Finding(const char* what) {
  std::fprintf(stderr, "rig_fuzzer: %s\n", what);
  std::abort();
}

void Check(bool condition, const char* what) {
  if (!condition) Finding(what);
}

void FuzzCsv(bool is_log, int rows, const std::string& text) {
  try {
    if (is_log) {
      const hbird::RigLog log =
          hbird::ParseRigLog(text, "fuzz.csv", kSamplePeriodS, rows);
      Check(log.angles_rad.rows() == rows && log.torque_nm.rows() == rows,
            "a log gave another number of rows than asked for");
      Check(log.angles_rad.allFinite() && log.torque_nm.allFinite(),
            "a log gave a non-finite number");
      Check(!text.empty() && text.back() == '\n',
            "a log without a final newline was accepted");
    } else {
      const Eigen::MatrixXd torque =
          hbird::ParseRigInput(text, "fuzz.csv", kSamplePeriodS, rows);
      Check(torque.rows() == rows && torque.allFinite(),
            "an input file gave wrong rows or a non-finite number");
    }
  } catch (const hbird::CsvError&) {
  }
}

void FuzzState(const std::string& text) {
  hbird::LearningState state;
  try {
    state = hbird::ParseLearningState(text, "fuzz.json");
  } catch (const hbird::LearningStateError&) {
    return;
  }
  const std::size_t size = 3 * static_cast<std::size_t>(state.num_samples);
  Check(state.next_trial == static_cast<int>(state.trials.size()) + 1,
        "a state whose next_trial disagrees with its history was accepted");
  Check(static_cast<std::size_t>(state.input_nm.size()) == size &&
            state.input_nm.allFinite(),
        "a state's input_nm has the wrong size or a non-finite number");
  Check(state.relative_degrees.size() == 3, "relative_degrees is not 3");
  for (const hbird::LearntTrial& trial : state.trials) {
    Check(static_cast<std::size_t>(trial.error_rad.size()) == size &&
              trial.error_rad.allFinite(),
          "a trial's error has the wrong size or a non-finite number");
    Check(trial.error_2norm_rad == hbird::ErrorTwoNorms(trial.error_rad),
          "a trial's norms disagree with its error");
    Check((state.input_from == hbird::InputSource::kLog) ==
              (trial.applied_input_nm.size() != 0),
          "applied inputs disagree with input_from");
  }
  std::string written;
  try {
    written = hbird::FormatLearningState(state);
  } catch (const hbird::LearningStateError&) {
    return;  // too large to write: refused with a line, as promised
  }
  try {
    const std::string again =
        hbird::FormatLearningState(hbird::ParseLearningState(written, "again"));
    Check(again == written, "a state does not survive its written form");
  } catch (const hbird::LearningStateError& error) {
    std::fprintf(stderr, "rig_fuzzer: written state refused: %s\n",
                 error.what());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  if (size > kMaxInputBytes) return -1;
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::size_t end = bytes.find('\n');
  if (end == std::string_view::npos) return -1;
  const std::string_view selector = bytes.substr(0, end);
  const std::string text(bytes.substr(end + 1));
  try {
    if (selector == "#state") {
      FuzzState(text);
      return 0;
    }
    const bool is_log = selector.starts_with("#log ");
    if (!is_log && !selector.starts_with("#input ")) return -1;
    const std::string_view count = selector.substr(is_log ? 5 : 7);
    int rows = 0;
    for (char c : count) {
      if (c < '0' || c > '9' || rows > 64) return -1;
      rows = rows * 10 + (c - '0');
    }
    if (rows < 1 || rows > 64) return -1;
    FuzzCsv(is_log, rows, text);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "rig_fuzzer: unexpected exception: %s\n",
                 error.what());
    std::abort();
  } catch (...) {
    Finding("an exception that is not a std::exception");
  }
  return 0;
}
