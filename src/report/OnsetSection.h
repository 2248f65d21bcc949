#pragma once
// The onset of rigidity in each sample (analysis/OnsetWindow.h), from its saved states' G_static
// (the static.linear group): phi_c, the first state above G_th; the state from which every later
// one is above it; and how many states in between are. Inside that window saved states above and
// below G_th alternate, so phi - phi_c there is not a distance from one onset: the states a claim
// uses at phi_c + dphi with dphi inside a window are not on one branch of G(phi). A state the
// rule of rest classed unjammed counts as below G_th (StaticState::unjammed_by_rule), as in
// find_phic: phi_c here is find_phic's.

#include <map>
#include <string>
#include <vector>

#include "analysis/OnsetWindow.h"
#include "report/Claims.h"
#include "report/Rows.h"

namespace fj::report {

// The onset window of one sample (compress key) from its states in `statics`; an empty window
// (first NaN) when the sample has no state there.
analysis::OnsetWindow onset_window_of(const std::vector<StaticState>& statics,
                                      const std::string& sample, double g_th);
// How many of the sample's states the rule classed unjammed have G_static above G_th.
std::size_t rigid_at_floor(const std::vector<StaticState>& statics, const std::string& sample,
                           double g_th);

// Every sample's window, by sample (compress key), from the find_phic rows with a G_th (the
// static method; none otherwise) and the samples' saved states.
using OnsetWindows = std::map<std::string, analysis::OnsetWindow>;
OnsetWindows onset_windows(const std::vector<Phic>& phic, const std::vector<StaticState>& statics);

// Whether a saved state (sample, phi) lies inside its sample's window: from phi_c up to the
// state from which every later one is rigid (never for a step, or a sample without a window).
bool in_onset_window(const OnsetWindows& w, const std::string& sample, double phi);

// "onset window (saved states' G_static) <sample>: [first, steady), k of n states above G_th;
// ..." for the samples with one; empty when there is none.
std::string onset_window_text(const OnsetWindows& w);

// A claim row whose states are not on one branch of G(phi): when any of `row.states` lies in
// its sample's window, a reproduced or deviates verdict becomes not resolved ("non-monotone
// onset: k of the n states ..."), and any other verdict says so in its detail. Claim 3 applies
// the same rule to its fitted states (ClaimJump.cpp); all_claims applies this to claims 4-7.
void flag_non_monotone_onset(ClaimRow& row, const OnsetWindows& w);

struct OnsetRow {
  double mu = 0.0;
  double t_relax_min = 0.0;
  std::string sample;
  analysis::OnsetWindow window;
  std::size_t rigid_at_floor = 0;  // states unjammed by the rule whose G_static exceeds G_th
};

// One row per sample of `statics` with a state above G_th, by mu and then sample key. G_th is
// find_phic's (from any of `phic`; no rows without one: the dynamic method); t_relax_min that of
// the sample's find_phic, else `t_relax_min` (the figures' compressions).
std::vector<OnsetRow> onset_rows(const std::vector<StaticState>& statics,
                                 const std::vector<Phic>& phic, double t_relax_min);

// Markdown: the table and the widest window; nothing when `rows` is empty.
std::string onset_section(const std::vector<OnsetRow>& rows);

}  // namespace fj::report
