#include "report/Verdict.h"

#include <algorithm>
#include <cstdio>

#include "analysis/LineFit.h"

namespace fj::report {

std::string Verdict::text() const {
  std::string head;
  switch (outcome) {
    case Outcome::kReproduced: head = "reproduced"; break;
    case Outcome::kDeviates: head = "deviates"; break;
    case Outcome::kNotResolved: head = "not resolved"; break;
    case Outcome::kNoPaperValue: head = "no paper value"; break;
  }
  return detail.empty() ? head : head + " (" + detail + ")";
}

Verdict reproduced(const std::string& d) { return {Outcome::kReproduced, d}; }
Verdict deviates(const std::string& d) { return {Outcome::kDeviates, d}; }
Verdict not_resolved(const std::string& why) { return {Outcome::kNotResolved, why}; }
Verdict not_tested(const std::string& why) { return not_resolved("not tested at this preset: " + why); }
Verdict no_paper_value(const std::string& d) { return {Outcome::kNoPaperValue, d}; }

std::string fmt(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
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

std::string fmt_pm(const Estimate& e) { return fmt_pm(e.value, e.error); }

Band band_pm(double centre, double half_width) {
  return {centre - half_width, centre + half_width, fmt(centre) + " ± " + fmt(half_width)};
}
Band band_above(double lo) { return {lo, INFINITY, "> " + fmt(lo)}; }
Band band_below(double hi) { return {-INFINITY, hi, "< " + fmt(hi)}; }

namespace {

std::string interval_text(double lo, double hi) { return "[" + fmt(lo) + ", " + fmt(hi) + "]"; }

}  // namespace

Verdict judge(const Estimate& ours, const Band& paper) {
  if (!std::isfinite(ours.value)) return not_resolved("no finite value");
  if (!std::isfinite(ours.error) || ours.error < 0.0) return not_resolved("no finite error");
  const double k = analysis::coverage_factor(ours.dof);
  if (!std::isfinite(k))
    return not_resolved("no degree of freedom for the error (dof = " + fmt(ours.dof) + ")");
  const double lo = ours.value - k * ours.error, hi = ours.value + k * ours.error;
  const std::string what = "2σ interval " + interval_text(lo, hi) +
                           (std::isinf(ours.dof) ? "" : " (t, dof " + fmt(ours.dof) + ")");
  const std::string band = interval_text(paper.lo, paper.hi);
  if (lo >= paper.lo && hi <= paper.hi) return reproduced(what + " inside " + band);
  if (hi < paper.lo || lo > paper.hi) return deviates(what + " outside " + band);
  // The sigma that would decide: inside the band, small enough to fit; outside, small enough
  // to leave it.
  const bool inside = ours.value >= paper.lo && ours.value <= paper.hi;
  const double distance = inside ? std::min(ours.value - paper.lo, paper.hi - ours.value)
                                 : std::max(paper.lo - ours.value, ours.value - paper.hi);
  return not_resolved(what + " overlaps " + band + "; σ <= " + fmt(distance / k) +
                      " would decide (σ = " + fmt(ours.error) + ")");
}

Verdict all_of(const std::vector<Verdict>& parts, const std::vector<std::string>& names) {
  if (parts.empty()) return not_resolved("nothing to judge");
  std::string deviating, open;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    std::string name = k < names.size() ? names[k] : std::to_string(k);
    if (!parts[k].detail.empty()) name += " (" + parts[k].detail + ")";
    if (parts[k].outcome == Outcome::kDeviates) deviating += (deviating.empty() ? "" : ", ") + name;
    if (parts[k].outcome == Outcome::kNotResolved) open += (open.empty() ? "" : ", ") + name;
  }
  if (!deviating.empty()) return deviates("at " + deviating);
  if (!open.empty()) return not_resolved("at " + open);
  return reproduced("every part: " + std::to_string(parts.size()));
}

std::string our_reading(const Band& b) { return "read as " + b.text + ", our band: the paper gives none"; }

}  // namespace fj::report
