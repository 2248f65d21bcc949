#include "protocol/Compress.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace fj::protocol {

std::vector<long> grid_steps(double phi_initial, double delta_phi, const std::vector<double>& save) {
  if (!(delta_phi > 0.0)) throw std::invalid_argument("compress: delta_phi must be > 0");
  std::vector<long> steps;
  for (double phi : save) {
    const double k = (phi - phi_initial) / delta_phi;
    const long kk = std::lround(k);
    if (kk < 0 || std::fabs(phi - (phi_initial + static_cast<double>(kk) * delta_phi)) > 1e-9) {
      std::ostringstream msg;
      msg << "compress: save phi " << phi << " is not on the grid phi_I + k delta_phi (phi_I = "
          << phi_initial << ", delta_phi = " << delta_phi << ")";
      throw std::invalid_argument(msg.str());
    }
    steps.push_back(kk);
  }
  std::sort(steps.begin(), steps.end());
  steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
  return steps;
}

void check_schedule(const CompressSpec& spec) {
  if (!(spec.coarse_delta_phi > 0.0)) return;
  if (!spec.relax.mechanical_rest)
    throw std::invalid_argument(
        "compress: a coarse schedule needs the rule of rest (it steps coarsely until a balanced "
        "state, which the cold rule does not test)");
  const double ratio = spec.coarse_delta_phi / spec.delta_phi;
  if (ratio < 1.0 || std::fabs(ratio - std::round(ratio)) > 1e-6) {
    std::ostringstream msg;  // a coarse step must land on the fine grid the saves are on
    msg << "compress: coarse_delta_phi = " << spec.coarse_delta_phi
        << " must be a whole multiple of delta_phi = " << spec.delta_phi;
    throw std::invalid_argument(msg.str());
  }
}

namespace {

// Relaxes at the current phi (and verifies, when the state is to be saved and a window is set).
SavedRest relax_here(dem::Simulation& sim, const CompressSpec& spec, bool verify) {
  const double t0 = sim.time();
  dem::RelaxResult r = dem::relax(sim, spec.relax);
  SavedRest out;
  out.pressure_change = std::numeric_limits<double>::quiet_NaN();
  if (verify && spec.relax.mechanical_rest && spec.verify_time > 0.0) {
    dem::RelaxSettings again = spec.relax;
    again.min_time = spec.verify_time;
    while (r.rest_class == dem::RestClass::kBalanced) {
      if (out.windows == spec.verify_max_windows) {
        std::ostringstream msg;
        msg << "compress: the state at phi = " << dem::packing_fraction(sim) << " kept changing its "
            << "pressure by more than verify_rtol = " << spec.verify_rtol << " over "
            << out.windows << " windows of " << spec.verify_time << " tau (last change "
            << out.pressure_change << ")";
        throw dem::RelaxationError(msg.str());
      }
      const double before = r.rest.pressure;
      r = dem::relax(sim, again);
      ++out.windows;
      out.pressure_change = std::fabs(r.rest.pressure - before) / before;
      if (out.pressure_change <= spec.verify_rtol) break;
    }
  }
  out.rest = r.rest;
  out.rest_class = r.rest_class;
  out.relax_time = sim.time() - t0;
  return out;
}

}  // namespace

void compress(const dem::SystemState& start, const CompressSpec& spec, const SavedCallback& saved,
              const CompressHooks& hooks, const CompressCursor* resume) {
  const double phi_initial = start.packing_fraction();
  const std::vector<long> steps = grid_steps(phi_initial, spec.delta_phi, spec.save);
  if (steps.empty()) return;
  check_schedule(spec);
  const long coarse = spec.coarse_delta_phi > 0.0
                          ? std::lround(spec.coarse_delta_phi / spec.delta_phi)
                          : 1L;
  const long fine_span = std::lround(spec.fine_above / spec.delta_phi);
  const auto phi_of = [&](long k) { return phi_initial + static_cast<double>(k) * spec.delta_phi; };
  const auto is_saved = [&](long k) { return std::binary_search(steps.begin(), steps.end(), k); };
  if (resume && (resume->k < 1 || resume->k > steps.back() ||
                 std::fabs(resume->state.packing_fraction() - phi_of(resume->k)) > 1e-9))
    throw std::invalid_argument("compress: the cursor to resume from is not on this compression's "
                                "grid (step " + std::to_string(resume->k) + ")");

  CompressCursor c;  // the schedule's state; c.state is only filled to hand it over
  c.phase = coarse > 1 ? CompressPhase::kSearch : CompressPhase::kFine;
  if (resume) {
    c.k = resume->k;
    c.phase = resume->phase;
    c.fine_until = resume->fine_until;
    c.last_unjammed = resume->last_unjammed;
    c.last_unjammed_k = resume->last_unjammed_k;
  }
  dem::Simulation sim(resume ? resume->state : start, spec.law, dem::ShearProtocol{},
                      spec.integrator);
  if (!resume) {
    if (is_saved(0)) {  // the start itself, relaxed once with friction on
      const SavedRest r = relax_here(sim, spec, true);
      saved(phi_initial, sim.state(), r);
    }
    c.last_unjammed = sim.state();
  }
  while (c.k < steps.back()) {
    const long stride = c.phase == CompressPhase::kFine ? 1 : coarse;
    const auto next_save = std::upper_bound(steps.begin(), steps.end(), c.k);
    const long k_next = std::min(c.k + stride, *next_save);
    dem::compress_to(sim, phi_of(k_next));
    const bool save = is_saved(k_next);
    const SavedRest r = relax_here(sim, spec, save);
    const bool balanced = spec.relax.mechanical_rest && r.rest_class == dem::RestClass::kBalanced;
    if (c.phase == CompressPhase::kSearch && balanced) {
      // Back to the last unjammed state and through phi_c finely; this excursion never happened.
      sim = dem::Simulation(*c.last_unjammed, spec.law, dem::ShearProtocol{}, spec.integrator);
      c.k = c.last_unjammed_k;
      c.phase = CompressPhase::kFine;
      c.last_unjammed.reset();
      continue;
    }
    c.k = k_next;
    if (hooks.progress) hooks.progress(phi_of(c.k));
    if (save) saved(phi_of(c.k), sim.state(), r);
    if (c.phase == CompressPhase::kSearch) {
      c.last_unjammed = sim.state();
      c.last_unjammed_k = c.k;
    } else if (c.phase == CompressPhase::kFine && coarse > 1) {
      if (balanced && !c.fine_until) c.fine_until = c.k + fine_span;
      if (c.fine_until && c.k >= *c.fine_until) c.phase = CompressPhase::kAbove;
    }
    if (c.k < steps.back() && hooks.checkpoint_due && hooks.checkpoint_due()) {
      c.state = sim.resume_state();  // with the springs of pairs just come apart
      hooks.checkpoint(c);
    }
  }
}

}  // namespace fj::protocol
