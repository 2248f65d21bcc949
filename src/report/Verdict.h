#pragma once
// The verdict rules of the report (docs/report.md), as pure functions:
//
// - value:  reproduced when |ours - paper| <= 2 sigma, sigma = sqrt(ours_err^2 + paper_err^2);
//           otherwise "deviates by k sigma (p%)". A paper statement without an error bar
//           ("phi_c ~ 0.84") is given an explicit reading error by the caller.
// - trend:  reproduced when the fitted slope has the claimed sign at >= 2 sigma; deviates when
//           it has the wrong sign at >= 2 sigma; otherwise not resolved.
// - bound:  reproduced when a relative difference or spread is <= a stated tolerance.
// - not resolved whenever the inputs cannot decide: group not run, too few points, a fit that
//           did not converge, an error that is not finite.

#include <string>

namespace fj::report {

enum class Outcome { kReproduced, kDeviates, kNotResolved, kNoPaperValue };

struct Verdict {
  Outcome outcome = Outcome::kNotResolved;
  std::string detail;  // e.g. "0.8 sigma", "by 3.1 sigma (12%)", "too few points (2 < 3)"
  std::string text() const;
};

Verdict reproduced(const std::string& detail = "");
Verdict deviates(const std::string& detail);
Verdict not_resolved(const std::string& why);
Verdict no_paper_value(const std::string& detail = "");

// The rules above. `sign` is +1 or -1; `min_points` the fewest points a trend may rest on.
Verdict judge_value(double ours, double ours_error, double paper, double paper_error);
Verdict judge_trend(double slope, double slope_error, std::size_t points, int sign,
                    std::size_t min_points = 3);
Verdict judge_bound(double relative, double tolerance, const std::string& what);

// "1.02 ± 0.03" with two significant digits of the error; "1.02" when the error is not finite
// or zero. fmt(v) is %.4g.
std::string fmt(double v);
std::string fmt_pm(double value, double error);

}  // namespace fj::report
