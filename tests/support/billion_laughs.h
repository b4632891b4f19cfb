// The billion-laughs YAML of the bound tests: nine anchors of nine aliases
// each (a0..a8, 342 bytes), 9^9 = 387,420,489 scalars once a8 is expanded.
// Callers add the key that refers to *a8 where they want it.
#ifndef HBIRD_TESTS_SUPPORT_BILLION_LAUGHS_H_
#define HBIRD_TESTS_SUPPORT_BILLION_LAUGHS_H_

#include <string>

namespace hbird::testing {

inline std::string BillionLaughAnchors() {
  std::string text = "a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int level = 1; level < 9; ++level) {
    const std::string previous = "*a" + std::to_string(level - 1);
    text += "a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
    for (int i = 0; i < 9; ++i) text += (i ? ", " : "") + previous;
    text += "]\n";
  }
  return text;
}

}  // namespace hbird::testing

#endif  // HBIRD_TESTS_SUPPORT_BILLION_LAUGHS_H_
