#pragma once
// The few statistics the report needs: mean and spread of a sample, and an ordinary least-squares
// line with the standard error of its slope (from the residuals; needs n >= 3).

#include <cstddef>
#include <vector>

namespace fj::report {

double mean(const std::vector<double>& v);
// Sample standard deviation (n - 1); 0 for one value, NaN for none.
double spread(const std::vector<double>& v);
// Standard error of the mean: spread / sqrt(n); NaN for fewer than 2 values.
double standard_error(const std::vector<double>& v);

struct Line {
  double slope = 0.0, intercept = 0.0;
  double slope_error = 0.0;  // NaN when n < 3 or x has no spread
  std::size_t n = 0;
};
Line fit_line(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace fj::report
