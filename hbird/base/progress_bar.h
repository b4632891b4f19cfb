// A progress bar with elapsed time and ETA on stderr, shared by the sweep
// (cases) and the renderer (frames). On a terminal it redraws one line in
// place; elsewhere (a log, a pipe) no bar is drawn: it either prints one
// plain line per step ("3/40 cases (7%), elapsed 0m12s, ETA 2m30s") or
// nothing at all, as its user chooses.
#ifndef HBIRD_BASE_PROGRESS_BAR_H_
#define HBIRD_BASE_PROGRESS_BAR_H_

#include <chrono>
#include <iosfwd>
#include <mutex>
#include <string>
#include <string_view>

namespace hbird {

// "1m05s", "2h03m"; "--" for an unknown (negative or non-finite) duration.
std::string FormatDuration(double seconds);

// Whether the process's stderr is a terminal (isatty).
bool StderrIsTerminal();

// Whether `stream` writes to a terminal: std::cerr or std::clog on a
// terminal stderr, std::cout on a terminal stdout; any other stream (a
// string, a file) is not one.
bool IsTerminal(const std::ostream& stream);

class ProgressBar {
 public:
  enum class OffTerminal {
    kLinePerStep,  // a log line per step (the sweep: cases are slow)
    kSilent,       // nothing (the renderer: a line per frame is noise)
  };

  // `total` steps named `unit` ("cases", "frames"). `terminal`: `err` is a
  // terminal (usually StderrIsTerminal()). `quiet`: draw nothing.
  ProgressBar(std::ostream& err, int total, std::string unit, bool terminal,
              OffTerminal off_terminal, bool quiet = false);

  // `steps` more are done; a non-empty `note` is appended to this line and
  // forces a redraw. Thread-safe. On a terminal, redraws at most every
  // 100 ms (and at the last step) so a fast loop is not slowed by it.
  void Advance(int steps = 1, std::string_view note = {});

  int done() const;

 private:
  using Clock = std::chrono::steady_clock;

  std::ostream& err_;
  const int total_;
  const std::string unit_;
  const bool terminal_;
  const OffTerminal off_terminal_;
  const bool quiet_;
  const Clock::time_point start_;
  Clock::time_point last_draw_;
  mutable std::mutex mutex_;
  int done_ = 0;
  bool drawn_ = false;
};

}  // namespace hbird

#endif  // HBIRD_BASE_PROGRESS_BAR_H_
