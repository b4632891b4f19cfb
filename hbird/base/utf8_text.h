// Whether bytes are UTF-8 text. YAML readers pass invalid bytes through
// unchanged but yaml-cpp's emitter writes each as U+FFFD, and
// nlohmann-json refuses them, so text hbird reads and writes back (a
// scenario's name becomes a directory and a JSON string) is checked once,
// where it comes in.
#ifndef HBIRD_BASE_UTF8_TEXT_H_
#define HBIRD_BASE_UTF8_TEXT_H_

#include <cstddef>
#include <optional>
#include <string_view>

namespace hbird {

// The offset of the first byte that does not start or continue a
// well-formed UTF-8 sequence (RFC 3629: no overlong forms, no surrogates,
// nothing above U+10FFFF), or nullopt when all of `text` is UTF-8.
std::optional<std::size_t> FirstInvalidUtf8Byte(std::string_view text);

}  // namespace hbird

#endif  // HBIRD_BASE_UTF8_TEXT_H_
