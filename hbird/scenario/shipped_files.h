// Where the files hbird ships (the stand model, the scenarios) are found, so
// a scenario runs from any directory and a run directory stays runnable when
// it is moved.
//
// A model path in a file is relative to that file (on the command line, to
// the shell's directory). A bare file name (no directory) that is not there
// is looked up in hbird's own model directories: `models/` beside the
// scenario's directory (a clone, or share/hbird of an install), the
// installed share/hbird/models, and the source tree's models/ (a build
// tree's binary). Without `plant.model_file`, the shipped stand model is
// looked up the same way.
//
// The resolved scenario names a model from hbird's own directories by its
// bare name, so it does not pin a path of this machine; any other model
// keeps its absolute path (the run's provenance records its SHA-256 either
// way).
#ifndef HBIRD_SCENARIO_MODEL_LOCATIONS_H_
#define HBIRD_SCENARIO_MODEL_LOCATIONS_H_

#include <filesystem>
#include <string>
#include <vector>

namespace hbird {

// The stand model hbird ships (models/hummingbird_stand.xml).
inline constexpr const char* kStandModelName = "hummingbird_stand.xml";

// hbird's own model directories, in search order, for a scenario read
// from `scenario_dir`.
std::vector<std::filesystem::path> ModelSearchDirectories(
    const std::filesystem::path& scenario_dir);

// The absolute path of `name` (a model path as written) read from a file
// in `scenario_dir` (or from the shell's directory when `from_command_line`).
// A bare name that does not exist there is searched in
// ModelSearchDirectories; when it is found nowhere, the path as first
// resolved (so the error names it).
std::string ResolveModelPath(const std::string& name,
                             const std::filesystem::path& scenario_dir,
                             bool from_command_line);

// What the resolved scenario writes for the model at `absolute_path`: its
// bare name when it is a model of hbird's own directories (any machine's
// hbird finds it again), otherwise the absolute path.
std::string PortableModelPath(const std::string& absolute_path);

// The shipped scenario NAME (scenarios/NAME.yaml of the installed share/hbird
// or of the source tree), or "" when there is none.
std::string FindShippedScenario(const std::string& name);

}  // namespace hbird

#endif  // HBIRD_SCENARIO_MODEL_LOCATIONS_H_
