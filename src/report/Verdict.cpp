#include "report/Verdict.h"

#include <cmath>
#include <cstdio>

namespace fj::report {

std::string Verdict::text() const {
  std::string head;
  switch (outcome) {
    case Outcome::kReproduced: head = "reproduced"; break;
    case Outcome::kDeviates: head = "deviates"; break;
    case Outcome::kNotResolved: head = "not resolved at this size"; break;
    case Outcome::kNoPaperValue: head = "no paper value"; break;
  }
  return detail.empty() ? head : head + " (" + detail + ")";
}

Verdict reproduced(const std::string& d) { return {Outcome::kReproduced, d}; }
Verdict deviates(const std::string& d) { return {Outcome::kDeviates, d}; }
Verdict not_resolved(const std::string& why) { return {Outcome::kNotResolved, why}; }
Verdict no_paper_value(const std::string& d) { return {Outcome::kNoPaperValue, d}; }

std::string fmt(double v) {
  if (std::isnan(v)) return "NaN";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string fmt_pm(double value, double error) {
  if (!std::isfinite(value)) return fmt(value);
  if (!std::isfinite(error) || error <= 0.0) return fmt(value);
  // Two significant digits of the error, the value to the same decimal.
  const int digits = 1 - static_cast<int>(std::floor(std::log10(error)));
  char buf[64];
  if (digits > 0 && digits < 12) {
    std::snprintf(buf, sizeof buf, "%.*f ± %.*f", digits, value, digits, error);
  } else {
    std::snprintf(buf, sizeof buf, "%.3g ± %.2g", value, error);
  }
  return buf;
}

Verdict judge_value(double ours, double ours_error, double paper, double paper_error) {
  if (!std::isfinite(ours)) return not_resolved("no finite value");
  const double oe = std::isfinite(ours_error) ? ours_error : 0.0;
  if (!std::isfinite(ours_error) && !(paper_error > 0.0))
    return not_resolved("no error bar on either side");
  const double sigma = std::sqrt(oe * oe + paper_error * paper_error);
  const double diff = std::fabs(ours - paper);
  const double pct = paper != 0.0 ? 100.0 * diff / std::fabs(paper) : NAN;
  char buf[96];
  if (sigma > 0.0) {
    const double k = diff / sigma;
    if (k <= 2.0) {
      std::snprintf(buf, sizeof buf, "%.1f sigma", k);
      return reproduced(buf);
    }
    std::snprintf(buf, sizeof buf, "by %.1f sigma, %.0f%%", k, pct);
    return deviates(buf);
  }
  if (diff == 0.0) return reproduced("exact");
  std::snprintf(buf, sizeof buf, "by %.0f%%", pct);
  return deviates(buf);
}

Verdict judge_trend(double slope, double slope_error, std::size_t points, int sign,
                    std::size_t min_points) {
  if (points < min_points)
    return not_resolved("too few points: " + std::to_string(points) + " < " +
                        std::to_string(min_points));
  if (!std::isfinite(slope) || !std::isfinite(slope_error))
    return not_resolved("slope or its error not finite");
  const double k = slope_error > 0.0 ? std::fabs(slope) / slope_error : INFINITY;
  char buf[96];
  std::snprintf(buf, sizeof buf, "slope %s at %.1f sigma", fmt_pm(slope, slope_error).c_str(), k);
  const bool right = (slope > 0.0) == (sign > 0) && slope != 0.0;
  if (k < 2.0) return not_resolved(std::string(buf) + ", below 2 sigma");
  return right ? reproduced(buf) : deviates(std::string(buf) + ", wrong sign");
}

Verdict judge_bound(double relative, double tolerance, const std::string& what) {
  if (!std::isfinite(relative)) return not_resolved(what + " not finite");
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s %.1f%% %s %.0f%%", what.c_str(), 100.0 * relative,
                relative <= tolerance ? "<=" : ">", 100.0 * tolerance);
  return relative <= tolerance ? reproduced(buf) : deviates(buf);
}

}  // namespace fj::report
