#include "report/OnsetSection.h"

#include <algorithm>
#include <cmath>
#include <map>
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
      g.push_back(st.g);
    }
  return analysis::onset_window(phi, g, g_th);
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
    rows.push_back({mu, t == t_relax.end() ? t_relax_min : t->second, sample, w});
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
                     step ? std::string("—") : std::to_string(w.above) + " of " + std::to_string(w.states)});
    if (!widest || width(w) > width(widest->window)) widest = &r;
  }
  s << table({"mu", "t_relax_min", "sample", "phi_c (first state above G_th)",
              "rigid from (every later state above G_th)", "window", "states above G_th in it"},
             cells);
  s << "\nBetween phi_c and the state from which every saved state is rigid, states above and "
       "below G_th alternate: phi - phi_c there is not a distance from one onset, and a state a "
       "claim uses at phi_c + dphi with dphi inside the window is not on one branch of G(phi). "
       "The widest window: "
    << (std::isfinite(width(widest->window)) ? fmt(width(widest->window)) : std::string("never closed"))
    << " at mu = " << fmt(widest->mu) << " (sample " << short_key(widest->sample) << ").\n";
  return s.str();
}

}  // namespace fj::report
