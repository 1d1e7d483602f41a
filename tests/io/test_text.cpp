// io/text: UTF-8 validity and the printable, bounded form of user text used in messages.
#include <gtest/gtest.h>

#include <string>

#include "pkm/io/text.hpp"

using namespace pkm::io;

TEST(Utf8, AcceptsValidSequencesOfEveryLength) {
  EXPECT_TRUE(is_utf8(""));
  EXPECT_TRUE(is_utf8("leg1"));
  EXPECT_TRUE(is_utf8("caf\xC3\xA9"));            // e acute, 2 bytes
  EXPECT_TRUE(is_utf8("\xE2\x88\x9A" "2"));       // square root sign, 3 bytes
  EXPECT_TRUE(is_utf8("\xF0\x9F\x94\xA9 bolt"));  // U+1F529, 4 bytes
  EXPECT_TRUE(is_utf8("\xF4\x8F\xBF\xBF"));       // U+10FFFF, the last code point
}

TEST(Utf8, FindsTheFirstInvalidByte) {
  EXPECT_EQ(first_invalid_utf8("leg\xE9" "1"), 3u);             // Latin-1 e acute
  EXPECT_EQ(first_invalid_utf8("ab\xC3"), 2u);                  // truncated sequence
  EXPECT_EQ(first_invalid_utf8("\xC0\xAF"), 0u);                // overlong '/'
  EXPECT_EQ(first_invalid_utf8("x\xED\xA0\x80"), 1u);           // a UTF-16 surrogate
  EXPECT_EQ(first_invalid_utf8("\xF4\x90\x80\x80"), 0u);        // above U+10FFFF
  EXPECT_EQ(first_invalid_utf8("ok\x80"), 2u);                  // a lone continuation byte
  EXPECT_EQ(first_invalid_utf8("\xC3\xA9\xFF"), 2u);            // after a valid one
}

TEST(Printable, EscapesBadBytesAndControlsAndBoundsTheLength) {
  EXPECT_EQ(printable("leg\xE9" "1"), "leg\\xE91");
  EXPECT_EQ(printable("a\nb"), "a\\x0Ab");
  EXPECT_EQ(printable("caf\xC3\xA9"), "caf\xC3\xA9");  // valid UTF-8 kept as it is
  const std::string long_text(200000, 'x');
  const std::string p = printable(long_text, 80);
  EXPECT_EQ(p, std::string(80, 'x') + "... (200000 bytes)");
  EXPECT_EQ(printable(std::string(80, 'y'), 80), std::string(80, 'y'));  // exactly at the limit: no cut
}
