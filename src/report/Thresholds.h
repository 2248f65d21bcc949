#pragma once
// Every number the report's rules use, in one table (docs/report.md prints it; a test checks
// that it does). They are our reading of the paper's words, fixed before any result was looked
// at, and not tuned to our numbers.

#include <string>
#include <string_view>

namespace fj::report {

struct Threshold {
  std::string_view name;
  double value;
  std::string_view rule;
};

inline constexpr Threshold kThresholds[] = {
    {"coverage", 0.9545,
     "two-sided probability of every '2 sigma' interval; its half-width is the Student-t "
     "quantile at the statistic's degrees of freedom times sigma (2 sigma when Gaussian)"},
    {"ratio_band", 0.10,
     "'~1', 'nearly', 'almost', 'independent': a ratio within 1 ± 0.10, a relative spread "
     "below 0.10"},
    {"plateau_band", 0.05, "second plateau: G / G(mu = 0) within 1 ± 0.05 (fit.plateau_rtol)"},
    {"plateau_run", 2, "second plateau: at least this many consecutive gamma0 on it"},
    {"linear_fraction", 0.90,
     "linear range: G at least this fraction of G at the smallest gamma0 (gamma_c: the first "
     "gamma0 below it; mu = 0 still linear on a second plateau)"},
    {"small_mu_plateau", 1e-4, "the paper's second plateau is at mu = 1e-5 and 1e-4: every mu of claim 1's shears (G vs gamma0) <= this"},
    {"small_mu_loop", 1e-6,
     "the paper's two-branch loop is at mu = 1e-6: judged at mu <= this, not tested otherwise "
     "(at 1e-5 the loop is mid-crossover)"},
    {"loop_first_branch", 0.2, "loop: first branch over gamma <= this times gamma_max"},
    {"loop_second_branch", 0.6, "loop: second branch over gamma >= this times gamma_max"},
    {"min_loop_points", 5, "loop: fewest points on a branch"},
    {"phi_c_reading", 0.005, "'phi_c ~ 0.84' read as 0.84 ± 0.005 (its last digit)"},
    {"z0_reading", 0.2, "'Z0 from ~4' and the frictionless Z_iso = 4 read as 4 ± 0.2"},
    {"small_mu_z0", 0.01,
     "'Z0 from 4 as mu -> 0' is judged at the smallest frictional mu when it is at most this "
     "(the smallest mu of the paper's Figs S6-S7)"},
    {"exponent_reading", 0.1, "'G ~ dphi', 'G'' ~ omega', 'a ~ 1/2' read as exponents ± 0.1"},
    {"jump_gamma0", 1e-6,
     "claim 3: the jump at phi_c is the paper's at gamma0 = 1e-6 (its Fig 3): judged there, not "
     "tested when the jump's shears (G vs phi) have none at it; a smaller gamma0 of them is judged "
     "beside it"},
    {"jump_exponent_gamma0", 1e-3,
     "claim 3: the exponent of G ~ (phi - phi_c) is the paper's at gamma0 = 1e-3: judged there, "
     "not tested when the jump's shears have none at it"},
    {"jump_delta_chi2", 4.0,
     "claim 3: the continuous G = A (phi - phi_0)^beta is rejected when its chi2 exceeds the "
     "jump model's by more than this (and the jump model when the reverse holds), in units of "
     "the better model's reduced chi2"},
    {"crossover_f", 0.5,
     "claim 4: a mu's crossover is covered when its fit points have G/G_lin on both sides of "
     "this (F's midpoint)"},
    {"min_scaling_points", 10, "the scaling fit is judged only over at least this many points"},
    {"min_trend_mu", 3, "a trend in mu is judged only over at least this many values of mu"},
    {"proportionality_resolution", 0.10,
     "G0 = s (Z0 - 3): the intercept c of the weighted G0 = c + s (Z0 - 3) must lie within "
     "0 ± this fraction of the largest G0"},
    {"cycle_converged", 0.05,
     "a shear's G converged: its last two cycles differ by at most this fraction of the last "
     "(the first cycle, the start-up, is never compared)"},
    {"omega_linear", 1e-2, "claim 6: G independent of omega for omega tau below this"},
};

// The table as Markdown rows "| name | value | rule |".
std::string thresholds_markdown();

// A threshold by name; std::logic_error when there is none (a typo in the code).
double threshold(std::string_view name);

}  // namespace fj::report
