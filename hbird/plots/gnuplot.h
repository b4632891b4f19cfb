// Running gnuplot safely: one runner and one quoting rule for every plot.
//
// No user string (scenario name, description, run directory, labels) ever
// reaches gnuplot as code. Scripts and data files are written under fixed
// names into a private workspace directory, gnuplot runs with that
// directory as its working directory (so the script names no paths), and
// text shown on a plot goes through GnuplotText, which yields a
// single-quoted literal: gnuplot performs no substitution inside one
// (neither `backquotes` nor @macros), a quote is doubled, and control
// characters (newlines included) are replaced, so nothing can end the
// command.
#ifndef HBIRD_PLOTS_GNUPLOT_H_
#define HBIRD_PLOTS_GNUPLOT_H_

#include <stdexcept>
#include <string>
#include <string_view>

#include "hbird/base/error_kinds.h"

namespace hbird {

// gnuplot is not installed (or not on PATH).
class PlotToolMissing : public RunError {
 public:
  using RunError::RunError;
};

// gnuplot failed, or a picture it wrote is incomplete; what() is one line.
class PlotError : public RunError {
 public:
  using RunError::RunError;
};

// `text` as a gnuplot single-quoted string literal, quotes included. With
// `enhanced`, the enhanced-text markup characters (_ ^ { } @ & ~ \) are
// escaped so they print as themselves.
std::string GnuplotText(std::string_view text, bool enhanced);

// A private directory for one gnuplot job, made inside `parent` (so its
// pictures can be renamed into place on the same file system) and removed
// with its contents on destruction.
class PlotWorkspace {
 public:
  explicit PlotWorkspace(const std::string& parent);
  ~PlotWorkspace();
  PlotWorkspace(const PlotWorkspace&) = delete;
  PlotWorkspace& operator=(const PlotWorkspace&) = delete;

  const std::string& path() const { return path_; }
  // Writes `contents` to the workspace file `name` (a fixed name).
  void Write(const std::string& name, std::string_view contents) const;

  // Runs `gnuplot <script_name>` in the workspace. Throws PlotToolMissing,
  // or PlotError with gnuplot's first error line if it exits non-zero or
  // reports an error on stderr.
  void RunGnuplot(const std::string& script_name) const;

  // Checks the workspace's PNG `name` is complete (png_check.h) and renames
  // it to `destination`. Throws PlotError naming the file.
  void InstallPng(const std::string& name,
                  const std::string& destination) const;
  // The same for an SVG: complete when it ends with its closing </svg>.
  void InstallSvg(const std::string& name,
                  const std::string& destination) const;

 private:
  std::string path_;
};

}  // namespace hbird

#endif  // HBIRD_PLOTS_GNUPLOT_H_
