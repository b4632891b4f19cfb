#include "hbird/plots/gnuplot.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "hbird/base/atomic_file.h"
#include "hbird/base/text_file.h"
#include "hbird/plots/png_check.h"

extern char** environ;

namespace hbird {
namespace {

namespace fs = std::filesystem;

constexpr const char* kLogName = "gnuplot.log";
constexpr std::size_t kMaxLogBytes = std::size_t{1} << 20;

// The first line of gnuplot's output that reports an error, or "".
std::string ErrorLine(const std::string& log) {
  std::istringstream lines(log);
  for (std::string current; std::getline(lines, current);) {
    std::string lower = current;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    // gnuplot prints the offending command and a caret line before it.
    if (lower.find("error") != std::string::npos ||
        lower.find("cannot") != std::string::npos) {
      return current;
    }
  }
  return "";
}

std::string LastLine(const std::string& log) {
  std::istringstream lines(log);
  std::string last;
  for (std::string line; std::getline(lines, line);) {
    if (line.find_first_not_of(" \t^") != std::string::npos) last = line;
  }
  return last;
}

}  // namespace

std::string GnuplotText(std::string_view text, bool enhanced) {
  std::string out = "'";
  for (const char c : text) {
    const unsigned char byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) {
      out += ' ';  // a newline would end the command: never passed on
    } else if (c == '\'') {
      out += "''";
    } else {
      if (enhanced && std::strchr("_^{}@&~\\", c) != nullptr) out += '\\';
      out += c;
    }
  }
  return out + "'";
}

PlotWorkspace::PlotWorkspace(const std::string& parent) {
  std::string pattern = (fs::path(parent) / ".hbird-plot-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw PlotError(fmt::format("cannot create a plot workspace in '{}': {}",
                                parent, std::strerror(errno)));
  }
  path_ = pattern;
}

PlotWorkspace::~PlotWorkspace() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

void PlotWorkspace::Write(const std::string& name,
                          std::string_view contents) const {
  WriteFileAtomically((fs::path(path_) / name).string(), contents);
}

void PlotWorkspace::RunGnuplot(const std::string& script_name) const {
  const std::string log_path = (fs::path(path_) / kLogName).string();
  const int log_fd =
      ::open(log_path.c_str(),
             O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0600);
  if (log_fd < 0) {
    throw PlotError(
        fmt::format("cannot create '{}': {}", log_path, std::strerror(errno)));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null",
                                   O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log_fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, log_fd, STDERR_FILENO);
  // The workspace as working directory: the script names no paths.
  posix_spawn_file_actions_addchdir_np(&actions, path_.c_str());
  std::string program = "gnuplot";
  std::string script = script_name;
  char* argv[] = {program.data(), script.data(), nullptr};
  pid_t pid = 0;
  const int spawned =
      posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(log_fd);
  if (spawned == ENOENT) {
    throw PlotToolMissing(
        "gnuplot not found, plots skipped (install gnuplot-nox)");
  }
  if (spawned != 0) {
    throw PlotError(
        fmt::format("cannot start gnuplot: {}", std::strerror(spawned)));
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    throw PlotToolMissing(
        "gnuplot not found, plots skipped (install gnuplot-nox)");
  }
  std::string log;
  try {
    log = ReadTextFile(log_path, kMaxLogBytes, "gnuplot log");
  } catch (const TextFileError&) {
    log = "(gnuplot's output could not be read)";
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string line = ErrorLine(log);
    throw PlotError(fmt::format(
        "gnuplot failed ({}): {}",
        WIFEXITED(status) ? fmt::format("exit status {}", WEXITSTATUS(status))
                          : fmt::format("signal {}", WTERMSIG(status)),
        line.empty() ? LastLine(log) : line));
  }
  if (const std::string line = ErrorLine(log); !line.empty()) {
    throw PlotError("gnuplot reported an error: " + line);
  }
}

void PlotWorkspace::InstallPng(const std::string& name,
                               const std::string& destination) const {
  const std::string from = (fs::path(path_) / name).string();
  if (const std::string defect = PngDefect(from); !defect.empty()) {
    throw PlotError(fmt::format("{} not written: {}", destination, defect));
  }
  // Replaces only a plain file: a link planted as the picture is refused.
  RequirePlainFileOrAbsent(destination);
  std::error_code error;
  fs::rename(from, destination, error);
  if (error) {
    throw PlotError(
        fmt::format("cannot write '{}': {}", destination, error.message()));
  }
}

void PlotWorkspace::InstallSvg(const std::string& name,
                               const std::string& destination) const {
  const std::string from = (fs::path(path_) / name).string();
  constexpr std::size_t kMaxSvgBytes = std::size_t{64} << 20;
  std::string text;
  try {
    text = ReadTextFile(from, kMaxSvgBytes, "SVG plot");
  } catch (const TextFileError& error) {
    throw PlotError(
        fmt::format("{} not written: {}", destination, error.what()));
  }
  const std::size_t end = text.rfind("</svg>");
  if (text.rfind("<svg", 0) == std::string::npos &&
      text.find("<svg") == std::string::npos) {
    throw PlotError(
        fmt::format("{} not written: no <svg> element", destination));
  }
  if (end == std::string::npos ||
      text.find_first_not_of(" \t\r\n", end + 6) != std::string::npos) {
    throw PlotError(fmt::format(
        "{} not written: incomplete (no closing </svg>)", destination));
  }
  std::error_code error;
  fs::rename(from, destination, error);
  if (error) {
    throw PlotError(
        fmt::format("cannot write '{}': {}", destination, error.message()));
  }
}

}  // namespace hbird
