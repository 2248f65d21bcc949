#pragma once
// The line y = s x through the origin by least squares (SPEC §4: G0 proportional to
// Z0 - Z_iso, supplement Eq. S18 and Fig. S6).
//   s = sum x y / sum x^2,  SE(s) = sqrt( (RSS / (n - 1)) / sum x^2 ),  RSS = sum (y - s x)^2.
// R^2: for a model without intercept the usual definition is the uncentred one,
//   r_squared = 1 - RSS / sum y^2   (R's lm(y ~ 0 + x), Eisenhauer 2003),
// the fraction of sum y^2 the line explains; it is always in [0, 1] but is inflated when the
// data sit far from the origin. We also report the centred
//   r_squared_centered = 1 - RSS / sum (y - mean y)^2,
// which compares the line with a constant and can be negative: a low value says the data
// are better described by a constant than by proportionality.

#include <cstddef>
#include <span>

namespace fj::analysis {

struct OriginLineFit {
  double slope = 0.0;
  double slope_error = 0.0;
  double r_squared = 0.0;           // uncentred (primary)
  double r_squared_centered = 0.0;  // centred
  double rss = 0.0;
  std::size_t n = 0;
};

// Throws std::invalid_argument naming the offending value: sizes differ, fewer than 2 points,
// a non-finite value, all x = 0, or all y = 0 (R^2 undefined).
OriginLineFit fit_line_through_origin(std::span<const double> x, std::span<const double> y);

}  // namespace fj::analysis
