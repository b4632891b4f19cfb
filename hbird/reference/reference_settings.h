// One term of a channel's reference r(t): a shape (step, sine, chirp, ...),
// zero before start_s and from end_s on, with an optional raised-cosine
// taper inside both ends. Shapes run on tau = t - start_s. A channel's
// reference is the sum of its terms, so value and slope continuity are the
// user's choice: a bare step jumps, a tapered one does not.
//
// Plain settings, as a scenario file writes them; the fields a type does not
// use keep their defaults (the scenario reader rejects them).
#ifndef HBIRD_REFERENCE_REFERENCE_SETTINGS_H_
#define HBIRD_REFERENCE_REFERENCE_SETTINGS_H_

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hbird {

enum class ReferenceType {
  kZero,
  kStep,         // amplitude_rad from start_s on
  kSmoothStep,   // 0 -> amplitude_rad over rise_time_s, (1 - cos) / 2
  kRamp,         // rate_radps * (t - start_s)
  kSine,         // periods whole periods of amplitude_rad sin(2 pi tau / T)
  kMultiSine,    // sum_i amplitudes_rad[i] sin(2 pi f_i tau + phases_rad[i])
  kChirp,        // amplitude_rad sin(phase), f0 -> f1 over duration_s
  kMinimumJerk,  // from_rad -> to_rad over duration_s (10t^3 - 15t^4 + 6t^5)
  kWaypoints,    // piecewise linear through (times_s, values_rad)
  kCsv,          // a trajectory from a CSV file, interpolated linearly
};

// The one table of reference types, in ReferenceType order: the name
// scenario files use and the keys of the type's own (besides type and the
// window start_s, end_s, taper_s; unused entries empty). The reader, the
// emitter, the schema's choices and the key list all follow it.
struct ReferenceTypeInfo {
  ReferenceType type;
  std::string_view name;
  std::array<std::string_view, 5> keys;
};

inline constexpr std::array<ReferenceTypeInfo, 10> kReferenceTypes = {{
    {ReferenceType::kZero, "zero", {}},
    {ReferenceType::kStep, "step", {"amplitude_rad"}},
    {ReferenceType::kSmoothStep,
     "smooth_step",
     {"amplitude_rad", "rise_time_s"}},
    {ReferenceType::kRamp, "ramp", {"rate_radps"}},
    {ReferenceType::kSine, "sine", {"amplitude_rad", "period_s", "periods"}},
    {ReferenceType::kMultiSine,
     "multi_sine",
     {"amplitudes_rad", "frequencies_hz", "phases_rad"}},
    {ReferenceType::kChirp,
     "chirp",
     {"amplitude_rad", "f0_hz", "f1_hz", "sweep", "duration_s"}},
    {ReferenceType::kMinimumJerk,
     "minimum_jerk",
     {"from_rad", "to_rad", "duration_s"}},
    {ReferenceType::kWaypoints, "waypoints", {"times_s", "values_rad"}},
    {ReferenceType::kCsv, "csv", {"file", "column", "file_sha256"}},
}};

constexpr bool ReferenceTypesInEnumOrder() {
  for (std::size_t i = 0; i < kReferenceTypes.size(); ++i) {
    if (static_cast<std::size_t>(kReferenceTypes[i].type) != i) return false;
  }
  return true;
}
static_assert(ReferenceTypesInEnumOrder(),
              "kReferenceTypes must list every ReferenceType in enum order");

// The names scenario files use, in ReferenceType order.
inline constexpr std::array<std::string_view, kReferenceTypes.size()>
    kReferenceTypeNames = [] {
      std::array<std::string_view, kReferenceTypes.size()> names{};
      for (std::size_t i = 0; i < names.size(); ++i) {
        names[i] = kReferenceTypes[i].name;
      }
      return names;
    }();

std::optional<ReferenceType> ReferenceTypeFromName(std::string_view name);
std::string_view ReferenceTypeName(ReferenceType type);

enum class ChirpSweep { kLinear, kLogarithmic };

struct ReferenceTerm {
  ReferenceType type = ReferenceType::kZero;
  // Window, every type: on at start_s, off (to zero) at end_s; taper_s > 0
  // fades in after start_s and out before end_s with (1 - cos) / 2.
  double start_s = 0.0;
  double end_s = std::numeric_limits<double>::infinity();
  double taper_s = 0.0;
  // step, smooth_step, sine, chirp: size of the shape.
  double amplitude_rad = 0.0;
  double rise_time_s = 0.5;  // smooth_step
  double rate_radps = 0.0;   // ramp
  double period_s = 1.0;     // sine
  int periods = 1;           // sine: whole periods, then zero
  // multi_sine: equal lengths.
  std::vector<double> amplitudes_rad;
  std::vector<double> frequencies_hz;
  std::vector<double> phases_rad;
  // chirp: instantaneous frequency f0 -> f1 over duration_s (then zero).
  double f0_hz = 0.1;
  double f1_hz = 1.0;
  ChirpSweep sweep = ChirpSweep::kLinear;
  double duration_s = 1.0;  // chirp, minimum_jerk
  // minimum_jerk: holds from_rad before and to_rad after the move.
  double from_rad = 0.0;
  double to_rad = 0.0;
  // waypoints and csv (filled from the file when the scenario is read):
  // times relative to start_s, increasing; linear between them, the last
  // value held after the last time.
  std::vector<double> times_s;
  std::vector<double> values_rad;
  // csv: the file (absolute after reading), the column used, and the
  // SHA-256 of the file's bytes (recorded, and checked on re-reading).
  std::string file;
  std::string column;
  std::string file_sha256;

  bool operator==(const ReferenceTerm&) const = default;
};

// r(t) of one channel is the sum of its terms (none: zero).
struct ChannelReference {
  std::vector<ReferenceTerm> terms;

  bool operator==(const ChannelReference&) const = default;
};

// The type-specific keys a term of `type` takes, besides type, start_s,
// end_s and taper_s (every type takes those).
std::vector<std::string_view> ReferenceTermKeys(ReferenceType type);

// Roll, pitch and yaw.
struct ReferenceSettings {
  std::array<ChannelReference, 3> channels;

  bool operator==(const ReferenceSettings&) const = default;
};

// A problem with a term's settings that no single-field rule catches: the
// offending key (relative to the term) and what was expected.
struct ReferenceTermProblem {
  std::string key;
  std::string message;
};

// Checks the term's settings as a whole (lengths, orderings, ranges that
// depend on the type). nullopt if the term is valid.
std::optional<ReferenceTermProblem> CheckReferenceTerm(
    const ReferenceTerm& term);

}  // namespace hbird

#endif  // HBIRD_REFERENCE_REFERENCE_SETTINGS_H_
