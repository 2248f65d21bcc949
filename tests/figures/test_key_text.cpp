// The numbers of the keys (figures/TableRows.h): enhanced text that gnuplot draws as a power of
// ten, not an identifier or "1e-2".

#include <gtest/gtest.h>

#include "figures/TableRows.h"

namespace fj::figures {
namespace {

TEST(KeyText, APowerOfTenIsDrawnAsOne) {
  EXPECT_EQ(key_number(0.01), "10^{-2}");
  EXPECT_EQ(key_number(1e-7), "10^{-7}");
  EXPECT_EQ(key_number(5e-7), "5×10^{-7}");
  EXPECT_EQ(key_number(-3e-3), "-3×10^{-3}");
  EXPECT_EQ(key_number(0.5), "0.5");
  EXPECT_EQ(key_number(1.0), "1");
  EXPECT_EQ(key_number(0.0), "0");
  EXPECT_EQ(key_number(0.0099999), "10^{-2}");  // rounded to three digits, carried
}

TEST(KeyText, MuIsTheGreekLetter) {
  EXPECT_EQ(mu_title(1e-2), "μ = 10^{-2}");
  EXPECT_EQ(mu_title(0.0), "μ = 0 (frictionless)");
  EXPECT_EQ(mu_title(0.1), "μ = 0.1");
}

}  // namespace
}  // namespace fj::figures
