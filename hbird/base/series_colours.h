// The colours of a sweep's series (one per law or other non-numeric swept
// setting), in order: gnuplot's default line types 1-8, so robustness.png
// and the report's own charts give a series the same colour.
#ifndef HBIRD_BASE_SERIES_COLOURS_H_
#define HBIRD_BASE_SERIES_COLOURS_H_

#include <array>

namespace hbird {

inline constexpr std::array<const char*, 8> kSeriesColours = {
    "#9400d3", "#009e73", "#56b4e9", "#e69f00",
    "#f0e442", "#0072b2", "#e51e10", "#000000"};

}  // namespace hbird

#endif  // HBIRD_BASE_SERIES_COLOURS_H_
