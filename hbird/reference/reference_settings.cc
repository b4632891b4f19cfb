#include "hbird/reference/reference_settings.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace hbird {

std::optional<ReferenceType> ReferenceTypeFromName(std::string_view name) {
  const auto it =
      std::find(kReferenceTypeNames.begin(), kReferenceTypeNames.end(), name);
  if (it == kReferenceTypeNames.end()) return std::nullopt;
  return static_cast<ReferenceType>(it - kReferenceTypeNames.begin());
}

std::string_view ReferenceTypeName(ReferenceType type) {
  return kReferenceTypeNames[static_cast<std::size_t>(type)];
}

std::vector<std::string_view> ReferenceTermKeys(ReferenceType type) {
  std::vector<std::string_view> keys;
  for (std::string_view key :
       kReferenceTypes[static_cast<std::size_t>(type)].keys) {
    if (!key.empty()) keys.push_back(key);
  }
  return keys;
}

namespace {

bool AllFinite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(),
                     [](double v) { return std::isfinite(v); });
}

std::optional<ReferenceTermProblem> Problem(std::string key,
                                            std::string message) {
  return ReferenceTermProblem{std::move(key), std::move(message)};
}

// times strictly increasing, values as many, everything finite.
std::optional<ReferenceTermProblem> CheckSamples(const ReferenceTerm& term) {
  if (term.times_s.empty()) {
    return Problem("times_s", "expected at least one time");
  }
  if (term.values_rad.size() != term.times_s.size()) {
    return Problem("values_rad",
                   fmt::format("expected {} values (one per time), got {}",
                               term.times_s.size(), term.values_rad.size()));
  }
  if (!AllFinite(term.times_s)) {
    return Problem("times_s", "expected finite times");
  }
  if (!AllFinite(term.values_rad)) {
    return Problem("values_rad", "expected finite values");
  }
  for (std::size_t i = 1; i < term.times_s.size(); ++i) {
    if (!(term.times_s[i] > term.times_s[i - 1])) {
      return Problem("times_s",
                     fmt::format("expected strictly increasing times, got {} "
                                 "after {}",
                                 term.times_s[i], term.times_s[i - 1]));
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<ReferenceTermProblem> CheckReferenceTerm(
    const ReferenceTerm& term) {
  if (!(term.end_s > term.start_s)) {
    return Problem("end_s", fmt::format("expected a time after start_s ({}), "
                                        "got {}",
                                        term.start_s, term.end_s));
  }
  if (term.taper_s > 0.0 && std::isfinite(term.end_s) &&
      2.0 * term.taper_s > term.end_s - term.start_s) {
    return Problem("taper_s",
                   fmt::format("expected at most half the window "
                               "(end_s - start_s = {} s), got {}",
                               term.end_s - term.start_s, term.taper_s));
  }
  switch (term.type) {
    case ReferenceType::kMultiSine:
      if (term.amplitudes_rad.empty()) {
        return Problem("amplitudes_rad", "expected at least one amplitude");
      }
      if (term.frequencies_hz.size() != term.amplitudes_rad.size()) {
        return Problem("frequencies_hz",
                       fmt::format("expected {} frequencies (one per "
                                   "amplitude), got {}",
                                   term.amplitudes_rad.size(),
                                   term.frequencies_hz.size()));
      }
      if (!term.phases_rad.empty() &&
          term.phases_rad.size() != term.amplitudes_rad.size()) {
        return Problem(
            "phases_rad",
            fmt::format("expected {} phases (one per amplitude) "
                        "or none, got {}",
                        term.amplitudes_rad.size(), term.phases_rad.size()));
      }
      if (!AllFinite(term.amplitudes_rad) || !AllFinite(term.frequencies_hz) ||
          !AllFinite(term.phases_rad)) {
        return Problem("amplitudes_rad", "expected finite numbers");
      }
      return std::nullopt;
    case ReferenceType::kChirp:
      if (term.sweep == ChirpSweep::kLogarithmic &&
          (term.f0_hz <= 0.0 || term.f1_hz <= 0.0)) {
        return Problem("f0_hz",
                       "expected f0_hz > 0 and f1_hz > 0 for a logarithmic "
                       "sweep");
      }
      return std::nullopt;
    case ReferenceType::kWaypoints:
    case ReferenceType::kCsv:
      return CheckSamples(term);
    default:
      return std::nullopt;
  }
}

}  // namespace hbird
