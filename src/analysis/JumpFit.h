#pragma once
// Is G(phi) discontinuous at phi_c? (SPEC §6 claim 3.) Two models of the states at and above
// phi_c, dphi = phi - phi_c >= 0, each with three parameters, fitted by profiling a grid of the
// non-linear ones with the linear ones solved exactly (weighted when errors are given):
//
//   jump        G = J + A dphi^a           (a on 0.05, 0.10, ..., 3; J >= 0, A linear)
//   continuous  G = A (dphi + eps)^beta    (eps on 40 points of [0, gap], the onset phi_0 =
//                                           phi_c - eps lies between the last unjammed state and
//                                           phi_c; beta on 0.05, ..., 3; A linear)
//
// J >= 0: a packing's G cannot step down at its own onset. Unbounded, a steep continuous rise
// (G ~ 0 at the first state above phi_c) is fitted by a -> 0 and J far below 0, a degenerate
// "jump"; on the bound J = 0 the jump model is the continuous one with its onset at phi_c.
// The continuous model is the alternative: with eps -> gap and beta -> 0 it can mimic a step
// only as far as the grid allows. `delta` = (chi2_cont - chi2_jump) / s, the continuous model's
// excess in units s of the better model's reduced chi^2 (at least 1 with given errors: the
// errors' own scale when they are right; the residuals' when no errors are given), so that a
// large positive delta rejects the continuous model and a large negative one the jump model.

#include <cstddef>
#include <span>

namespace fj::analysis {

struct JumpFitResult {
  double jump = 0.0, jump_error = 0.0;  // J and its standard error (at the best a)
  double exponent = 0.0;                // a of the jump model
  double chi2_jump = 0.0, chi2_continuous = 0.0;
  double beta = 0.0, eps = 0.0;         // the continuous model's best
  double delta = 0.0;                   // see above
  std::size_t n = 0, dof = 0;           // points, n - 3
};

// `dphi` >= 0 (at least one = 0 is typical: the state at phi_c), `g` finite, `errors` empty or
// all > 0; `gap` = phi_c - (the last unjammed phi) > 0. Needs >= 4 points. Throws
// std::invalid_argument naming the offending value.
JumpFitResult fit_jump(std::span<const double> dphi, std::span<const double> g,
                       std::span<const double> errors, double gap);

}  // namespace fj::analysis
