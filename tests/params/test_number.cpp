// The one rule for text to number (params/Number.h): the whole text, correctly rounded, finite.

#include <gtest/gtest.h>

#include <cstring>

#include "params/Number.h"
#include "params/Params.h"

namespace fj::params {
namespace {

TEST(Number, RealsAsWrittenReadBackBitForBit) {
  for (double v : {0.1, 1e-7, 0.8395000000000001, -2.5e-300, 4.9e-324, 1.7976931348623157e308}) {
    const auto back = parse_real(real_text(v));
    ASSERT_TRUE(back.has_value()) << real_text(v);
    EXPECT_EQ(std::memcmp(&*back, &v, sizeof v), 0) << real_text(v);
  }
  EXPECT_EQ(parse_real("+0.5"), 0.5);
  EXPECT_EQ(parse_real("1e-02"), 0.01);
  EXPECT_EQ(parse_real("64"), 64.0);
}

TEST(Number, RefusesWhatIsNotWhollyAFiniteNumber) {
  for (const char* bad : {"", " 1", "1 ", "1.5abc", "abc", "++1", "inf", "nan", "1e400", "0x10",
                          "1,5", "+"})
    EXPECT_FALSE(parse_real(bad).has_value()) << "'" << bad << "'";
}

TEST(Number, IntegersAlsoAsWholeReals) {
  EXPECT_EQ(parse_integer("64"), 64);
  EXPECT_EQ(parse_integer("+7"), 7);
  EXPECT_EQ(parse_integer("-3"), -3);
  EXPECT_EQ(parse_integer("1e8"), 100000000);
  for (const char* bad : {"1.5", "++5", "1e19", "", "7 atoms"})
    EXPECT_FALSE(parse_integer(bad).has_value()) << "'" << bad << "'";
}

TEST(Number, ErrorsNameWhatFailed) {
  EXPECT_EQ(real_of("2.5", "x"), 2.5);
  EXPECT_EQ(integer_of("12", "x"), 12);
  try {
    real_of("0.1o", "manifest m.txt:3: param phi");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "manifest m.txt:3: param phi: '0.1o' is not a number");
  }
  try {
    integer_of("1.5", "atom id");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "atom id: '1.5' is not an integer");
  }
}

}  // namespace
}  // namespace fj::params
