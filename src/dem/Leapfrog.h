#pragma once
// The kick and drift of one block of particles (SPEC §3, leapfrog with SLLOD), given the total
// force and tangential-force sum of each particle. Straight-line code with selects, so the
// compiler vectorises it; the Lees-Edwards wrap is Box::image (selects).
//
//   p_y <- p_y + dt F_y
//   p_x <- p_x + dt (F_x - gammadot (p_y,old + p_y,new)/2)        (time-centred SLLOD term)
//   w   <- w + dt T / I,  T = -(d/2) sum F_t
//   y   <- y + dt p_y / m
//   x   <- x + dt p_x / m + dgamma (y_old + y_new)/2              (affine part: exactly dgamma)

#include <cstddef>

#include "dem/Box.h"

namespace fj::dem {

struct ParticleView {
  double* x;
  double* y;
  double* px;
  double* py;
  double* spin;
  double* vx;           // p / m, read by the pair loop
  double* vy;
  double* radius_spin;  // (d/2) w, read by the pair loop
  const double* radius;
  const double* inv_mass;
  const double* inv_inertia;
};

struct LeapfrogStep {
  double dt;
  double strain_rate;  // gammadot(t_n)
  double dgamma;       // gamma(t_n+1) - gamma(t_n)
  double L;
  double offset_next;  // reduced Lees-Edwards offset at t_n+1
};

// Advances particles [begin, end); fx, fy, ft and the outputs pxm, pym, wm (time-centred
// momenta and spin, for the kinetic observables) are indexed from `begin`.
inline void leapfrog(const ParticleView& v, const LeapfrogStep& s, std::size_t begin,
                     std::size_t end, const double* __restrict fx, const double* __restrict fy,
                     const double* __restrict ft, double* __restrict pxm,
                     double* __restrict pym, double* __restrict wm) {
  double* __restrict x = v.x;
  double* __restrict y = v.y;
  double* __restrict px = v.px;
  double* __restrict py = v.py;
  double* __restrict spin = v.spin;
  double* __restrict vx = v.vx;
  double* __restrict vy = v.vy;
  double* __restrict rw = v.radius_spin;
  const double* __restrict radius = v.radius;
  const double* __restrict inv_mass = v.inv_mass;
  const double* __restrict inv_inertia = v.inv_inertia;
  const double dt = s.dt, rate = s.strain_rate, dgamma = s.dgamma, L = s.L, half = 0.5 * s.L;
  const double off = s.offset_next;

#pragma omp simd
  for (std::size_t i = begin; i < end; ++i) {
    const std::size_t b = i - begin;
    const double inv_m = inv_mass[i];
    const double py0 = py[i], px0 = px[i], w0 = spin[i];
    const double py1 = py0 + dt * fy[b];
    const double px1 = px0 + dt * (fx[b] - rate * 0.5 * (py0 + py1));
    const double w1 = w0 + dt * (-radius[i] * ft[b]) * inv_inertia[i];
    const double vx1 = px1 * inv_m, vy1 = py1 * inv_m;
    const double y0 = y[i];
    double y1 = y0 + dt * vy1;
    double x1 = x[i] + dt * vx1 + dgamma * 0.5 * (y0 + y1);
    Box::image(x1, y1, L, half, off);  // back into the box, Lees-Edwards across a y face

    x[i] = x1;
    y[i] = y1;
    px[i] = px1;
    py[i] = py1;
    spin[i] = w1;
    vx[i] = vx1;
    vy[i] = vy1;
    rw[i] = radius[i] * w1;
    pxm[b] = 0.5 * (px0 + px1);
    pym[b] = 0.5 * (py0 + py1);
    wm[b] = 0.5 * (w0 + w1);
  }
}

}  // namespace fj::dem
