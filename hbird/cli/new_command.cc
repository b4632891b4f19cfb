#include "hbird/cli/new_command.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <memory>
#include <ostream>
#include <regex>

#include "hbird/base/atomic_file.h"
#include "hbird/base/exit_code.h"
#include "hbird/base/shell_quote.h"
#include "hbird/base/text_file.h"
#include "hbird/base/version.h"
#include "hbird/cli/command_errors.h"
#include "hbird/cli/command_set.h"
#include "hbird/scenario/scenario_error.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/scenario/shipped_files.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;

// Names that are one file name on every system: no path, no spaces, no
// characters a shell or a file system treats specially.
bool IsPlainName(const std::string& name) {
  static const std::regex plain("[A-Za-z0-9][A-Za-z0-9_.-]{0,63}");
  return std::regex_match(name, plain) && name.find("..") == std::string::npos;
}

// The template's text: a shipped scenario by name, else a file.
std::pair<std::string, std::string> TemplateText(const std::string& from) {
  std::string path = FindShippedScenario(from);
  if (path.empty()) {
    if (!fs::exists(from)) {
      throw ScenarioError(fmt::format(
          "--from {}: expected the name of a shipped scenario (see the list "
          "in the docs, e.g. paper_gilc) or a scenario file",
          from));
    }
    path = from;
  }
  return {path, ReadTextFile(path, kMaxScenarioFileBytes, "scenario file")};
}

// The template with its name replaced and a first line saying where it
// came from; a template without a `name:` line gets one.
std::string Retitled(const std::string& text, const std::string& name,
                     const std::string& from) {
  static const std::regex name_line("^name:[^\\n]*", std::regex::multiline);
  const std::string header = fmt::format(
      "# {}: made by `hbird new` (hbird {}) from {}. Check it with\n"
      "# `hbird validate {}.yaml`; every key: `hbird schema`.\n",
      name, kVersion, from, name);
  if (std::regex_search(text, name_line)) {
    return header + std::regex_replace(text, name_line, "name: " + name,
                                       std::regex_constants::format_first_only);
  }
  return header + "name: " + name + "\n" + text;
}

// A relative plant.model_file of the template named the model from the
// template's directory: the copy names it so that it is found from
// anywhere (hbird's own model by its bare name, any other by its absolute
// path). Block-style lines `model_file: PATH` (the shipped scenarios');
// anything else is left as written.
std::string WithPortableModel(const std::string& text,
                              const std::string& template_path) {
  static const std::regex model_line(
      "^([ \\t]*model_file:[ \\t]*)\"?([^\"#\\n]*?)\"?([ \\t]*(#[^\\n]*)?)$",
      std::regex::multiline);
  std::string out;
  std::sregex_iterator it(text.begin(), text.end(), model_line), end;
  std::size_t last = 0;
  for (; it != end; ++it) {
    const std::smatch& m = *it;
    const fs::path written = m[2].str();
    std::string value = m[2].str();
    if (!written.empty() && written.is_relative()) {
      const std::string resolved = ResolveModelPath(
          written.string(), fs::path(template_path).parent_path(), false);
      value = PortableModelPath(resolved);
    }
    out += text.substr(last, m.position(0) - last);
    out += m[1].str() + value + m[3].str();
    last = m.position(0) + m.length(0);
  }
  return out + text.substr(last);
}

// The template's own run directory (`output:` block, `directory:` line)
// becomes runs/NAME, so the new scenario's results never land in, and move
// aside, the template's. A template without one gets the default, which
// is runs/NAME already.
std::string WithOwnOutputDirectory(const std::string& text,
                                   const std::string& name) {
  static const std::regex directory_line(
      "^([ \\t]+directory:[ \\t]*)(\"[^\"\\n]*\"|[^#\\n]*?)([ \\t]*(#.*)?)$");
  std::istringstream lines(text);
  std::string out, line;
  bool in_output = false;
  while (std::getline(lines, line)) {
    if (!line.empty() && line[0] != ' ' && line[0] != '\t' && line[0] != '#') {
      in_output = line.rfind("output:", 0) == 0;
    }
    std::smatch m;
    if (in_output && std::regex_match(line, m, directory_line)) {
      line = m[1].str() + "runs/" + name + m[3].str();
    }
    out += line + "\n";
  }
  if (!text.empty() && text.back() != '\n') out.pop_back();
  return out;
}

// Creates `path` exclusively (never over a file, never through a link).
void WriteNewFile(const std::string& path, const std::string& text) {
  const int fd = open(
      path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) {
    const int error = errno;
    throw ScenarioError(
        error == EEXIST
            ? fmt::format("{}: already exists; choose another NAME or --out",
                          path)
            : fmt::format("{}: cannot create ({})", path, strerror(error)));
  }
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = errno;
      close(fd);
      unlink(path.c_str());
      throw OutputError(
          fmt::format("{}: write failed ({})", path, strerror(error)));
    }
    written += static_cast<std::size_t>(n);
  }
  if (close(fd) != 0) {
    const int error = errno;
    unlink(path.c_str());
    throw OutputError(
        fmt::format("{}: write failed ({})", path, strerror(error)));
  }
}

}  // namespace

int NewCommand(const NewOptions& options, LawRegistry& registry,
               std::ostream& out, std::ostream& err) {
  return RunReportingErrors(err, kExitBadInput, [&] {
    if (!IsPlainName(options.name)) {
      throw ScenarioError(fmt::format(
          "new {}: expected a name of letters, digits, '_', '-' or '.' "
          "(at most 64, no path), as it becomes the file and run directory",
          options.name));
    }
    const auto [template_path, text] = TemplateText(options.from);
    const std::string path = options.output_file.empty()
                                 ? options.name + ".yaml"
                                 : options.output_file;
    WriteNewFile(path, Retitled(WithOwnOutputDirectory(
                                    WithPortableModel(text, template_path),
                                    options.name),
                                options.name, options.from));
    try {
      LoadScenarioFile(path, registry);  // as `run` reads it, from here
    } catch (...) {
      std::error_code ignored;
      fs::remove(path, ignored);  // ours: written a moment ago
      throw;
    }
    out << "new scenario: " << fs::absolute(path).lexically_normal().string()
        << "\n"
        << "next: hbird validate " << ShellQuote(path) << " && hbird run "
        << ShellQuote(path) << "\n";
    return kExitOk;
  });
}

void AddNewCommand(CommandSet& commands) {
  auto options = std::make_shared<NewOptions>();
  CLI::App* command = commands.Add(
      "new", "Start a scenario of your own from a shipped one (NAME.yaml)",
      [options](CommandContext& context) {
        return NewCommand(*options, context.laws, context.out, context.err);
      });
  command->add_option("NAME", options->name, "The scenario's name")->required();
  command->add_option(
      "--from", options->from,
      "A shipped scenario's name (default paper_noilc) or a scenario file");
  command->add_option("-o,--out", options->output_file,
                      "The file to write (default NAME.yaml here)");
}

}  // namespace hbird
