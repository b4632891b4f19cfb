// The vocabulary of the scenario schema (scenario_schema.h): a field is a
// name, a pointer to the value, a rule (its type and allowed range), a unit
// and a one-line description. Archives (scenario_reader, scenario_emitter,
// scenario_keys) visit the fields and interpret each rule: reading and
// validating, writing YAML, or listing the keys.
#ifndef HBIRD_SCENARIO_FIELD_RULES_H_
#define HBIRD_SCENARIO_FIELD_RULES_H_

#include <map>
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hbird {

// A finite number (or each element of a 3-vector) for which ok() holds.
// `note` explains a sentinel value; the emitter writes it as a comment.
struct NumberRule {
  const char* expected;  // "a number > 0", for "expected ..., got ..."
  bool (*ok)(double);
  const char* note = nullptr;
  bool infinity_ok = false;  // +infinity (.inf) allowed too
};

inline constexpr NumberRule kAnyNumber{"a number", [](double) { return true; }};
inline constexpr NumberRule kPositive{"a number > 0",
                                      [](double v) { return v > 0; }};
inline constexpr NumberRule kNonNegative{"a number >= 0",
                                         [](double v) { return v >= 0; }};
// A model-mismatch factor: beyond a thousand either way the perturbed plant
// is another machine (and at 1e300 it stops responding, or overflows).
inline constexpr NumberRule kScale{
    "a scale factor in [0.001, 1000]",
    [](double v) { return v >= 1e-3 && v <= 1e3; }};
// A centre-of-mass offset (m): inside the Hummingbird's 0.54 m frame
// (AscTec: 0.17 m arms); beyond it gravity's torque means nothing here.
inline constexpr NumberRule kComOffset{
    "a number in [-0.5, 0.5] (m, within the airframe)",
    [](double v) { return v >= -0.5 && v <= 0.5; }};
inline constexpr NumberRule kPositiveOrHover{
    "a number > 0 (or -1: hover, m g)",
    [](double v) { return v > 0 || v == -1; }, "-1: hover, m g"};
// Bounds past which a stand parameter describes no stand hbird can model
// (and at 1e300 the physics overflows): generous, far outside any real
// Hummingbird or bearing, so they refuse only nonsense.
// Rotor speed: the Hummingbird's limit is 838 rad/s; 10^4 rad/s is ~95,000
// rpm.
inline constexpr NumberRule kRotorSpeedOrModel{
    "a number in (0, 10000] rad/s (or -1: the model file's)",
    [](double v) { return (v > 0 && v <= 1e4) || v == -1; },
    "-1: the model file's"};
// Joint dry friction: the rotors' authority about hover is 0.45 N m.
inline constexpr NumberRule kFrictionTorqueOrKeep{
    "a number in [0, 100] N m (or -1: keep the model file's value)",
    [](double v) { return (v >= 0 && v <= 100) || v == -1; },
    "-1: the model file's value"};
inline constexpr NumberRule kFrictionTorqueOrNominal{
    "a number in [0, 100] N m (or -1: the nominal plant's)",
    [](double v) { return (v >= 0 && v <= 100) || v == -1; },
    "-1: the nominal plant's"};
// Joint viscous damping: 100 N m s/rad stops the 0.007 kg m^2 stand within
// 70 microseconds.
inline constexpr NumberRule kDampingOrKeep{
    "a number in [0, 100] N m s/rad (or -1: keep the model file's value)",
    [](double v) { return (v >= 0 && v <= 100) || v == -1; },
    "-1: the model file's value"};
inline constexpr NumberRule kDampingOrNominal{
    "a number in [0, 100] N m s/rad (or -1: the nominal plant's)",
    [](double v) { return (v >= 0 && v <= 100) || v == -1; },
    "-1: the nominal plant's"};
// A motor lag beyond 10 s (a whole trial) is a motor that never answers.
inline constexpr NumberRule kMotorLag{
    "a number in [0, 10] s", [](double v) { return v >= 0 && v <= 10; }};
inline constexpr NumberRule kMotorLagOrNominal{
    "a number in [0, 10] s (or -1: the nominal plant's)",
    [](double v) { return (v >= 0 && v <= 10) || v == -1; },
    "-1: the nominal plant's"};
// Initial-state scatter: a standard deviation beyond half a turn, or beyond
// 100 rad/s, is no scatter about rest.
inline constexpr NumberRule kInitialAngleStd{
    "a number in [0, pi/2] rad",
    [](double v) { return v >= 0 && v <= std::numbers::pi / 2; }};
inline constexpr NumberRule kInitialRateStd{
    "a number in [0, 100] rad/s", [](double v) { return v >= 0 && v <= 100; }};
inline constexpr NumberRule kPositiveOrInfinity{"a number > 0 (or .inf: never)",
                                                [](double v) { return v > 0; },
                                                nullptr, true};
inline constexpr NumberRule kTiltLimit{"a number in (0, pi]", [](double v) {
                                         return v > 0 && v <= std::numbers::pi;
                                       }};
inline constexpr NumberRule kOpenUnitInterval{
    "a number in (0, 1)", [](double v) { return v > 0 && v < 1; }};
// MIL-F-8785C's low-altitude model holds from 10 to 1000 ft.
inline constexpr NumberRule kDrydenHeight{
    "a height in [3.048, 304.8] m (10 to 1000 ft, the low-altitude model)",
    [](double v) { return v >= 3.048 - 1e-12 && v <= 304.8 + 1e-12; }};

// An integer in [low, high]; even ones only if `even` (video 4:2:0 chroma).
struct IntegerRule {
  long long low;
  long long high;
  bool even = false;
};

// Any integer in [0, 2^64).
struct SeedRule {};

// true or false.
struct FlagRule {};

// Any string (always written double-quoted). A non-null `empty_expected`
// rejects an empty value: "expected <empty_expected>, got nothing".
// `default_text` describes a default that depends on the file (listing).
struct TextRule {
  const char* empty_expected = nullptr;
  const char* default_text = nullptr;
};

// One of a fixed set of names, stored as an enum.
template <typename Enum>
struct Choice {
  std::string_view name;
  Enum value;
};
template <typename Enum>
struct ChoiceRule {
  std::span<const Choice<Enum>> choices;
};

// One of a fixed set of names, stored as the name itself.
struct NameChoiceRule {
  const std::vector<std::string>& (*names)();
};

// An MJCF model path: relative to the scenario file (to the working
// directory when given by --set), made absolute; a bare name not found there
// is looked up as shipped_files.h says, and so is `default_name`.
struct ModelFileRule {
  const char* default_name;
};

// Trial numbers in [1, trials] or "last" (kLastTrial); with `events`, also
// "events" (kEventTrials: the first trial of every event).
struct TrialListRule {
  bool events = false;
};

// A point's target angle (rad): a finite number, or the word `reference`
// (stored as nullopt): the reference's own value at that instant.
struct TargetRule {};

// Law plugins: shared-library paths, relative to the scenario file, loaded
// into the registry as they are read.
struct PluginListRule {};

// An event's `set`: a map of scenario key paths (as for --set) to values,
// checked when the event's scenario is read (scenario_events.h).
struct AssignmentsRule {};

// The law's own settings: a map of name -> number or list of numbers (or a
// word, for a choice setting), checked by the law registry (not by the
// schema). `words`: the choice settings' words (LawSettings::choices), so
// the emitter writes the word.
struct LawSettingsRule {
  const std::map<std::string, std::vector<std::string>>* words = nullptr;
};

template <typename T, typename Rule>
struct FieldSpec {
  std::string_view name;
  T* value;
  Rule rule;
  std::string_view unit;  // "" for dimensionless, names, flags
  std::string_view description;
  // The emitter leaves the key out while it has its default (a key added
  // after runs were shared: their resolved scenario, and so its SHA-256,
  // stays what it was).
  bool omit_default = false;
};

template <typename T, typename Rule>
FieldSpec<T, Rule> Field(std::string_view name, T* value, Rule rule,
                         std::string_view unit, std::string_view description) {
  return {name, value, rule, unit, description};
}
template <typename T, typename Rule>
FieldSpec<T, Rule> OptionalField(std::string_view name, T* value, Rule rule,
                                 std::string_view unit,
                                 std::string_view description) {
  return {name, value, rule, unit, description, true};
}

// A nested map read by the struct's own Serialize. Flow sections are written
// on one line ({a: 1, b: 2}).
template <typename T>
struct SectionSpec {
  std::string_view name;
  T* value;
  std::string_view description;
  bool flow = false;
  // The emitter leaves the section out while it equals T{} (a section
  // added after runs were shared: their resolved scenario, and so its
  // SHA-256 in summary.json, stays what it was).
  bool omit_default = false;
};

template <typename T>
SectionSpec<T> Section(std::string_view name, T* value,
                       std::string_view description) {
  return {name, value, description, false};
}
template <typename T>
SectionSpec<T> OptionalSection(std::string_view name, T* value,
                               std::string_view description) {
  return {name, value, description, false, true};
}
template <typename T>
SectionSpec<T> FlowSection(std::string_view name, T* value,
                           std::string_view description) {
  return {name, value, description, true};
}

// A list of maps each with a `type` that selects which keys it takes
// (disturbance_types.h).
template <typename T>
struct TypedListSpec {
  std::string_view name;
  std::vector<T>* value;
  std::string_view description;
};

template <typename T>
TypedListSpec<T> TypedList(std::string_view name, std::vector<T>* value,
                           std::string_view description) {
  return {name, value, description};
}

// A list of maps, each read by its element's Serialize (events, a
// channel's tracking points and windows).
template <typename T>
struct SectionListSpec {
  std::string_view name;
  std::vector<T>* value;
  std::string_view description;
};

template <typename T>
SectionListSpec<T> SectionList(std::string_view name, std::vector<T>* value,
                               std::string_view description) {
  return {name, value, description};
}

// A key the scenario accepts and leaves to another reader (e.g. `sweep`).
struct IgnoredSpec {
  std::string_view name;
  std::string_view description;
};

inline IgnoredSpec Ignored(std::string_view name,
                           std::string_view description) {
  return {name, description};
}

// A channel's reference: one typed map (a single term) or a list of them
// (their sum); each term's `type` selects the keys it takes
// (reference/reference_settings.h).
template <typename T>
struct ChannelTermsSpec {
  std::string_view name;
  T* value;
  std::string_view description;
};

template <typename T>
ChannelTermsSpec<T> ChannelTerms(std::string_view name, T* value,
                                 std::string_view description) {
  return {name, value, description};
}

// Validation across fields (and defaults that depend on other fields), run
// by the reader at its place in the table; other archives skip it.
class Checker;
template <typename T>
using CheckFn = void (*)(T*, const Checker&);

}  // namespace hbird

#endif  // HBIRD_SCENARIO_FIELD_RULES_H_
