// The one check of every numeric command-line option (pipeline/cli/NumberOption.h): the params rule
// for what a number is, and a stated range.

#include <gtest/gtest.h>

#include "pipeline/cli/NumberOption.h"

namespace fj::pipeline {
namespace {

// What the validator says of `text`: "" when it passes.
std::string verdict(const CLI::Validator& v, const std::string& text) {
  std::string s = text;
  return v(s);
}

TEST(NumberOption, ARealMustBeFiniteAndInItsRange) {
  const CLI::Validator gamma0 = real_in(range_of("find_phic.gamma0"));
  for (const char* bad : {"nan", "-nan", "NAN", "inf", "-inf", "infinity", "1e400", "0x1p-3", " 1e-4", "1e-4x", ""})
    EXPECT_NE(verdict(gamma0, bad).find("is not a finite number"), std::string::npos) << "'" << bad << "'";
  for (const char* bad : {"1e300", "0", "-1e-6", "1.0000001", "1e-13", "4.9e-324"})
    EXPECT_EQ(verdict(gamma0, bad), "'" + std::string(bad) + "' is out of range: allowed [1e-12, 1]") << bad;
  for (const char* good : {"1e-7", "+1e-7", "1", "0.5"}) EXPECT_EQ(verdict(gamma0, good), "") << good;
  EXPECT_EQ(gamma0.get_description(), "in [1e-12, 1]");
}

TEST(NumberOption, AnIntegerMustBePlainDecimalAndInItsRange) {
  const CLI::Validator seed = integer_in(range_of("generate.seeds"));
  for (const char* bad : {"nan", "inf", "010", "0x10", "1e3", "1.5", "", "-", "99999999999999999999"})
    EXPECT_NE(verdict(seed, bad).find("is not a decimal integer"), std::string::npos) << "'" << bad << "'";
  EXPECT_EQ(verdict(seed, "-1"), "'-1' is out of range: allowed [0, 1e+18]");
  EXPECT_EQ(verdict(seed, "2000000000000000000"), "'2000000000000000000' is out of range: allowed [0, 1e+18]");
  for (const char* good : {"0", "7", "+7", "1000000000000000000"}) EXPECT_EQ(verdict(seed, good), "") << good;
}

TEST(NumberOption, AnOptionTakesTheRangeOfTheKeyItStandsFor) {
  EXPECT_EQ(range_of("compress.mu").text(), "[0, inf)");
  EXPECT_EQ(range_of("compress.phi_max").text(), "(0, 0.95)");
  EXPECT_THROW(range_of("compress.nu"), std::logic_error);
}

}  // namespace
}  // namespace fj::pipeline
