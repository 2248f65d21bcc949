#pragma once
// The sample statistics the report needs: mean, spread and standard error of the mean (the line
// fits are analysis/LineFit.h).

#include <cstddef>
#include <vector>

namespace fj::report {

double mean(const std::vector<double>& v);
// Sample standard deviation (n - 1); 0 for one value, NaN for none.
double spread(const std::vector<double>& v);
// Standard error of the mean: spread / sqrt(n); NaN for fewer than 2 values.
double standard_error(const std::vector<double>& v);

}  // namespace fj::report
