#pragma once
// The one value rule of the report (docs/report.md), and the verdicts it gives.
//
// Every claim is reduced to a statistic with a standard error and its degrees of freedom
// (`Estimate`), and the paper's statement to a band of values (`Band`: "0.52 ± 0.01" is
// [0.51, 0.53], "> 1" is (1, inf), "~1" is 1 ± kThresholds ratio_band). With k the Student-t
// factor of a 2 sigma (95.45%) interval at that many degrees of freedom (Gaussian: k = 2):
//
//   reproduced    [value - k sigma, value + k sigma] lies inside the band;
//   deviates      it lies wholly outside the band;
//   not resolved  otherwise, saying the sigma that would decide (inside, or outside).
//
// A non-finite value or error is not resolved; so is a claim whose data were not run.

#include <cmath>
#include <string>
#include <vector>

namespace fj::report {

enum class Outcome { kReproduced, kDeviates, kNotResolved, kNoPaperValue };

struct Verdict {
  Outcome outcome = Outcome::kNotResolved;
  std::string detail;  // e.g. "2σ interval [0.49, 0.55] inside [0.42, 0.62]"
  std::string text() const;
};

Verdict reproduced(const std::string& detail = "");
Verdict deviates(const std::string& detail);
Verdict not_resolved(const std::string& why);
// Not resolved because the preset has no data at the paper's point: "not tested at this preset: <why>".
Verdict not_tested(const std::string& why);
Verdict no_paper_value(const std::string& detail = "");

// A statistic: its value, its standard error, and the degrees of freedom of that error
// (infinite: known or Gaussian).
struct Estimate {
  double value = NAN;
  double error = NAN;
  double dof = INFINITY;
};

// The values the paper's statement allows, [lo, hi] (lo = -inf or hi = +inf for a one-sided
// statement), and how the statement was read ("0.52 ± 0.01", "> 1").
struct Band {
  double lo = -INFINITY, hi = INFINITY;
  std::string text;
};
Band band_pm(double centre, double half_width);  // [c - h, c + h], "c ± h"
Band band_above(double lo);                      // (lo, inf), "> lo"
Band band_below(double hi);                      // (-inf, hi), "< hi"

// A band the paper does not give, read by us from its words ("~0.84", "~1", "proportional"):
// "read as 0.84 ± 0.005, our band: the paper gives none", so that a reader sees which verdicts
// rest on our reading (issue 37).
std::string our_reading(const Band& b);

// The value rule.
Verdict judge(const Estimate& ours, const Band& paper);
// Several parts of one quantity (one per mu, say): deviates when any part deviates, reproduced
// when every part is reproduced, otherwise not resolved; the deciding parts named, each with its
// own detail.
Verdict all_of(const std::vector<Verdict>& parts, const std::vector<std::string>& names);

// "1.02 ± 0.03" with two significant digits of the error; "1.02" when the error is not finite
// or zero. fmt(v) is %.4g.
std::string fmt(double v);
std::string fmt_pm(double value, double error);
std::string fmt_pm(const Estimate& e);

}  // namespace fj::report
