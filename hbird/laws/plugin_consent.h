// Whether a law plugin that a file names (a scenario's `plugins:`, a sweep
// grid over it, a run directory's scenario.yaml) may be opened. Opening a
// shared library runs its code (its constructors run inside dlopen), so a
// file someone else wrote must not do that without the user saying so on
// the command itself: `--allow-plugins` (every library the files name) or
// `--plugin PATH` (that library, loaded before any file is read). The
// default refuses. docs/trust.md is the trust model.
#ifndef HBIRD_LAWS_PLUGIN_CONSENT_H_
#define HBIRD_LAWS_PLUGIN_CONSENT_H_

#include <string>

namespace hbird {

struct PluginConsent {
  // The user allowed every plugin the files of this command name.
  bool allow_named_by_files = false;
  // How the user would allow it where the refusal is read (the command
  // line's words, or the Python keyword).
  std::string how_to_allow =
      "pass --allow-plugins, or load it yourself with --plugin PATH";
};

}  // namespace hbird

#endif  // HBIRD_LAWS_PLUGIN_CONSENT_H_
