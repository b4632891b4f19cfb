#include "hbird/base/utf8_text.h"

#include <gtest/gtest.h>

#include <string>

namespace hbird {
namespace {

TEST(Utf8Text, AcceptsAsciiAndEveryWellFormedLength) {
  EXPECT_FALSE(FirstInvalidUtf8Byte("").has_value());
  EXPECT_FALSE(FirstInvalidUtf8Byte("name: paper_gradient\n").has_value());
  // é (2 bytes), € (3), U+10FFFF (4), the largest code point.
  EXPECT_FALSE(FirstInvalidUtf8Byte("\xC3\xA9 \xE2\x82\xAC \xF4\x8F\xBF\xBF")
                   .has_value());
  EXPECT_FALSE(FirstInvalidUtf8Byte("\xEF\xBB\xBF" "a").has_value());  // BOM
}

TEST(Utf8Text, NamesTheFirstByteThatIsNotUtf8) {
  EXPECT_EQ(FirstInvalidUtf8Byte("abc\xBD" "def"), 3u);  // lone continuation
  EXPECT_EQ(FirstInvalidUtf8Byte("ab\xC3"), 2u);          // cut short
  EXPECT_EQ(FirstInvalidUtf8Byte("\xE2\x82"), 0u);        // cut short
  EXPECT_EQ(FirstInvalidUtf8Byte("a\xC0\xAF"), 1u);       // overlong '/'
  EXPECT_EQ(FirstInvalidUtf8Byte("\xE0\x80\xAF"), 0u);    // overlong '/'
  EXPECT_EQ(FirstInvalidUtf8Byte("\xED\xA0\x80"), 0u);    // surrogate D800
  EXPECT_EQ(FirstInvalidUtf8Byte("\xF4\x90\x80\x80"), 0u);  // above 10FFFF
  EXPECT_EQ(FirstInvalidUtf8Byte("\xFF\xFE" "a"), 0u);    // UTF-16 BOM
  EXPECT_EQ(FirstInvalidUtf8Byte("\xC3\xA9\xC3"), 2u);    // after a good one
}

}  // namespace
}  // namespace hbird
