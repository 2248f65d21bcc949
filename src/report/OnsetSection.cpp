#include "report/OnsetSection.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "report/MarkdownTable.h"
#include "report/Verdict.h"

namespace fj::report {

analysis::OnsetWindow onset_window_of(const std::vector<StaticState>& statics,
                                      const std::string& sample, double g_th) {
  std::vector<double> phi, g;
  for (const auto& st : statics)
    if (st.sample == sample) {
      phi.push_back(st.phi);
      g.push_back(st.unjammed_by_rule ? 0.0 : st.g);  // below G_th, as find_phic takes it
    }
  return analysis::onset_window(phi, g, g_th);
}

std::size_t rigid_at_floor(const std::vector<StaticState>& statics, const std::string& sample,
                           double g_th) {
  std::size_t n = 0;
  for (const auto& st : statics) n += st.sample == sample && st.unjammed_by_rule && st.g > g_th;
  return n;
}

OnsetWindows onset_windows(const std::vector<Phic>& phic, const std::vector<StaticState>& statics) {
  OnsetWindows out;
  for (const auto& f : phic) {
    if (!std::isfinite(f.g_th) || out.count(f.sample)) continue;
    out[f.sample] = onset_window_of(statics, f.sample, f.g_th);  // none above: first is NaN
  }
  return out;
}

bool in_onset_window(const OnsetWindows& w, const std::string& sample, double phi) {
  const auto it = w.find(sample);
  if (it == w.end() || it->second.is_step() || !std::isfinite(it->second.first)) return false;
  const auto& o = it->second;
  return phi >= o.first - 1e-9 && (!std::isfinite(o.steady) || phi < o.steady - 1e-9);
}

std::string onset_window_text(const OnsetWindows& w) {
  std::string out;
  for (const auto& [sample, o] : w) {
    if (!std::isfinite(o.first)) continue;
    if (!out.empty()) out += "; ";
    out += sample.substr(0, 12);
    out += ": ";
    if (o.is_step()) {
      out += "a step at ";
      out += fmt(o.first);
      continue;
    }
    out += "[";
    out += fmt(o.first);
    out += ", ";
    out += std::isfinite(o.steady) ? fmt(o.steady) : std::string("never");
    out += "), ";
    out += std::to_string(o.above);
    out += " of ";
    out += std::to_string(o.states);
    out += " states above G_th";
  }
  return out.empty() ? out : "onset window (saved states' G_static) " + out;
}

void flag_non_monotone_onset(ClaimRow& row, const OnsetWindows& w) {
  std::size_t k = 0;
  std::set<std::string> samples;
  for (const UsedState& s : row.states)
    if (in_onset_window(w, s.sample, s.phi)) {
      ++k;
      samples.insert(s.sample.substr(0, 12));
    }
  if (k == 0) return;
  std::string names;
  for (const auto& s : samples) names += (names.empty() ? "" : ", ") + s;
  const std::string why = "non-monotone onset: " + std::to_string(k) + " of the " +
                          std::to_string(row.states.size()) +
                          " states it uses lie in their sample's onset window (samples " + names +
                          "), where saved states above and below G_th alternate: not one branch "
                          "of G(phi)";
  const Outcome o = row.verdict.outcome;
  if (o == Outcome::kReproduced || o == Outcome::kDeviates)
    row.verdict = not_resolved(why + "; without it: " + row.verdict.text());
  else
    row.verdict.detail += (row.verdict.detail.empty() ? "" : "; ") + why;
}

std::vector<OnsetRow> onset_rows(const std::vector<StaticState>& statics,
                                 const std::vector<Phic>& phic, double t_relax_min) {
  double g_th = NAN;
  std::map<std::string, double> t_relax;
  for (const auto& f : phic) {
    if (std::isfinite(f.g_th)) g_th = f.g_th;
    t_relax[f.sample] = f.t_relax_min;
  }
  std::vector<OnsetRow> rows;
  if (!std::isfinite(g_th)) return rows;
  std::map<std::string, double> mu_of;
  for (const auto& st : statics) mu_of.emplace(st.sample, st.mu);
  for (const auto& [sample, mu] : mu_of) {
    const analysis::OnsetWindow w = onset_window_of(statics, sample, g_th);
    if (!std::isfinite(w.first)) continue;
    const auto t = t_relax.find(sample);
    rows.push_back({mu, t == t_relax.end() ? t_relax_min : t->second, sample, w,
                    rigid_at_floor(statics, sample, g_th)});
  }
  std::stable_sort(rows.begin(), rows.end(), [](const OnsetRow& a, const OnsetRow& b) {
    return a.mu < b.mu || (a.mu == b.mu && a.t_relax_min > b.t_relax_min);
  });
  return rows;
}

namespace {

// steady - first; infinite when no saved state past the window is above G_th for good.
double width(const analysis::OnsetWindow& w) {
  return std::isfinite(w.steady) ? w.steady - w.first : INFINITY;
}

}  // namespace

std::string onset_section(const std::vector<OnsetRow>& rows) {
  if (rows.empty()) return "";
  std::ostringstream s;
  s << "\n## The onset of rigidity in each sample (saved states' G_static)\n\n";
  std::vector<std::vector<std::string>> cells;
  const OnsetRow* widest = nullptr;
  for (const auto& r : rows) {
    const auto& w = r.window;
    const bool step = w.is_step();
    cells.push_back({fmt(r.mu), fmt(r.t_relax_min), short_key(r.sample), fmt(w.first),
                     std::isfinite(w.steady) ? fmt(w.steady) : std::string("never"),
                     step ? std::string("0 (a step)") : fmt(width(w)),
                     step ? std::string("—") : std::to_string(w.above) + " of " + std::to_string(w.states),
                     std::to_string(r.rigid_at_floor)});
    if (!widest || width(w) > width(widest->window)) widest = &r;
  }
  s << table({"mu", "t_relax_min", "sample", "phi_c (the first state above G_th that is not unjammed by the rule)",
              "rigid from (every later state above G_th)", "window", "states above G_th in it",
              "unjammed by the rule, G_static > G_th"},
             cells);
  s << "\nBetween phi_c and the state from which every saved state is rigid, states above and "
       "below G_th alternate: phi - phi_c there is not a distance from one onset, and a state a "
       "claim uses at phi_c + dphi with dphi inside the window is not on one branch of G(phi). "
       "A state the rule of rest classed unjammed (it relaxed until P < relax.P_floor) counts as "
       "below G_th, as find_phic takes it, so phi_c here is find_phic's; the last column counts "
       "such states whose G_static was above G_th all the same (a tenuous network stopped at the "
       "floor, not at rest: pipeline/runs/JammingScan.h). The widest window: "
    << (std::isfinite(width(widest->window)) ? fmt(width(widest->window)) : std::string("never closed"))
    << " at mu = " << fmt(widest->mu) << " (sample " << short_key(widest->sample) << ").\n";
  return s.str();
}

}  // namespace fj::report
