#pragma once
// The one rule by which the report combines several measurements of one quantity (claim 6's
// G'' slope over states, claim 7's a over mu, ...) into one Estimate (Verdict.h), so that no
// two claims weigh disagreeing parts differently (issue 37):
//
//   value   the inverse-variance mean of the parts;
//   error   1 / sqrt(sum of weights), scaled up by the Birge ratio sqrt(chi2 / (n - 1)) when the
//           parts scatter more than their errors allow (chi2 / (n - 1) > 1);
//   dof     n - 1 when so scaled (the scatter is then the error's only measure); otherwise the
//           Welch-Satterthwaite dof of the mean from the parts' own dof (infinite when theirs
//           are), so that a mean of few-point fits is not judged as if Gaussian.
//
// A part with a non-finite value or an error that is not finite and > 0 is left out (counted
// in `left_out`). An error of exactly 0 (an exact fit) is floored at 1e-12 of the value scale
// first, so that its weight stays finite. No part: a NaN Estimate.

#include <cstddef>
#include <vector>

#include "report/Verdict.h"

namespace fj::report {

struct Combined {
  Estimate estimate;
  double chi2 = 0.0;      // of the parts about the mean
  bool scaled = false;    // the error was scaled by the Birge ratio
  std::size_t used = 0, left_out = 0;
};

Combined combine(const std::vector<Estimate>& parts);

// How the rule went, for a row's `how`: "inverse-variance mean of n; chi2/(n-1) = x: error
// scaled, dof n-1" or "...: consistent".
std::string combine_text(const Combined& c);

}  // namespace fj::report
