// Simulation::fire(): FIRE iterations (Fire.h) on the engine's own pair loop.
//
// One iteration, from positions x_n and the velocities v that drifted them there (over path_dt):
//   1. pair loop at x_n on the law at rest (ContactLaw.h, evaluate_static: no dashpots, the
//      Coulomb test made with delta + v_t path_dt): the springs take the relative tangential
//      displacement of the drift that brought the disks here while they stick, as in the dynamics;
//   2. gather: each particle's force (F_x, F_y, T / r) and the block sums of P = F.v, |v|^2,
//      |F|^2 (v = (v_x, v_y, r w));
//   3. the FIRE decision from those sums (every thread takes the same);
//   4. move: v <- 0 on a restart; v += dt F / m, w += dt T / I; v <- keep v + push F; x += dt v.
// The sums are taken over fixed blocks in order, so the iterations are bitwise the same for
// any thread count.

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "dem/ReductionBlocks.h"
#include "dem/Simulation.h"

namespace fj::dem {

void Simulation::halt() {
  for (auto* v : {&p_.px, &p_.py, &p_.spin}) std::fill(v->begin(), v->end(), 0.0);
  for (auto* v : {&vx_, &vy_, &radius_spin_}) std::fill(v->begin(), v->end(), 0.0);
}

void Simulation::fire_gather() {
  using namespace reduction;
  const std::size_t n = p_.size();
  const BlockRange mine = of_this_thread(n, kParticleBlock);
  for (std::size_t b = mine.first; b < mine.last; ++b) {
    const std::size_t begin = b * kParticleBlock, end = std::min(n, begin + kParticleBlock);
    double bfx[kParticleBlock], bfy[kParticleBlock], bft[kParticleBlock];
    sum_forces(begin, end, bfx, bfy, bft);  // in the order the dynamics sums
    FireSums s;
    for (std::size_t i = begin; i < end; ++i) {
      const std::size_t k = i - begin;
      const double fr = -bft[k];  // T / r = -(sum F_t)
      fire_fx_[i] = bfx[k];
      fire_fy_[i] = bfy[k];
      fire_fr_[i] = fr;
      s.power += bfx[k] * vx_[i] + bfy[k] * vy_[i] + fr * radius_spin_[i];
      s.vv += vx_[i] * vx_[i] + vy_[i] * vy_[i] + radius_spin_[i] * radius_spin_[i];
      s.ff += bfx[k] * bfx[k] + bfy[k] * bfy[k] + fr * fr;
    }
    fire_sums_[b] = s;
  }
#pragma omp barrier
}

void Simulation::fire_move(const FireMix& mix, double offset) {
  using namespace reduction;
  const std::size_t n = p_.size();
  const BlockRange mine = of_this_thread(n, kParticleBlock);
  const double dt = mix.dt, keep = mix.keep, push = mix.push, L = box_.L, half = 0.5 * L;
  const double frictional = law_.frictional() ? 1.0 : 0.0;  // mu = 0: no rotation (SPEC §2)
  const double* x_ref = list_.x_ref.data();
  const double* y_ref = list_.y_ref.data();
  for (std::size_t b = mine.first; b < mine.last; ++b) {
    const std::size_t begin = b * kParticleBlock, end = std::min(n, begin + kParticleBlock);
    double max_disp2 = 0.0;
    for (std::size_t i = begin; i < end; ++i) {
      const double r = radius_[i];
      double vx = mix.restart ? 0.0 : vx_[i], vy = mix.restart ? 0.0 : vy_[i];
      double rw = mix.restart ? 0.0 : radius_spin_[i];
      vx += dt * fire_fx_[i] * inv_mass_[i];
      vy += dt * fire_fy_[i] * inv_mass_[i];
      rw += frictional * dt * r * r * fire_fr_[i] * inv_inertia_[i];  // r dw = r dt T / I
      vx = keep * vx + push * fire_fx_[i];
      vy = keep * vy + push * fire_fy_[i];
      rw = frictional * (keep * rw + push * fire_fr_[i]);
      double x = p_.x[i] + dt * vx, y = p_.y[i] + dt * vy;
      Box::image(x, y, L, half, offset);
      p_.x[i] = x;
      p_.y[i] = y;
      p_.px[i] = vx * p_.mass[i];
      p_.py[i] = vy * p_.mass[i];
      p_.spin[i] = rw / r;
      vx_[i] = vx;
      vy_[i] = vy;
      radius_spin_[i] = rw;
      double ddx = x - x_ref[i], ddy = y - y_ref[i];
      Box::minimum_image(ddx, ddy, L, offset);
      max_disp2 = std::max(max_disp2, ddx * ddx + ddy * ddy);
    }
    particle_sums_[b].max_disp2 = max_disp2;
  }
#pragma omp barrier
}

void Simulation::fire(FireState& state, const FireParameters& parameters,
                      std::uint64_t iterations) {
  apply_edits();
  const std::size_t n = p_.size();
  for (auto* v : {&fire_fx_, &fire_fy_, &fire_fr_}) v->resize(n);
  fire_sums_.resize(reduction::count(n, reduction::kParticleBlock));
  const ContactLaw& law = law_;  // through evaluate_static: the dashpots play no part
  const double offset = box_.reduced_offset(), dt_integrator = settings_.dt;
  const bool stale_at_start = list_.stale(max_disp_, box_);
  const double offset_ref = list_.offset_ref, lab_offset = box_.strain * box_.L;

#pragma omp parallel num_threads(threads_)
  {
    FireState s = state;  // every thread its own copy: the same sums give the same decisions
    double max_disp = max_disp_;
    bool list_stale = stale_at_start;
    const auto rebuild_if_stale = [&] {
      if (!list_stale) return;
#pragma omp single
      rebuild();
      max_disp = 0.0;
      list_stale = false;
    };
    for (std::uint64_t it = 0; it < iterations; ++it) {
      rebuild_if_stale();
      pair_loop<true, false, true>(law, s.path_dt, 0.0, offset);  // ends with a barrier
      fire_gather();                                         // ends with a barrier
      double power = 0.0, vv = 0.0, ff = 0.0;
      for (const FireSums& b : fire_sums_) {
        power += b.power;
        vv += b.vv;
        ff += b.ff;
      }
      const FireMix mix = fire_update(s, parameters, dt_integrator, power, vv, ff);
      fire_move(mix, offset);  // ends with a barrier
      s.path_dt = mix.dt;
      double max_disp2 = 0.0;
      for (const ParticleSums& b : particle_sums_) max_disp2 = std::max(max_disp2, b.max_disp2);
      max_disp = std::sqrt(max_disp2);
      list_stale = list_.stale(max_disp, lab_offset, offset_ref);
    }
    // The last drift into the springs, so that the state is the minimiser's exactly.
    rebuild_if_stale();
    pair_loop<true, false, true>(law, s.path_dt, 0.0, offset);
    s.path_dt = 0.0;
#pragma omp master
    {
      state = s;
      steps_ += iterations;
      max_disp_ = max_disp;
    }
  }
}

}  // namespace fj::dem
