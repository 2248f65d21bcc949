#pragma once
// The pair loop: contact forces of a range of listed pairs (SPEC §2 through ContactLaw.h).
//
// Written as one flat loop over pairs with selects instead of branches, so that the compiler
// vectorises it (gathers of the two disks' data, then straight-line arithmetic). IEEE
// arithmetic without contraction gives the same bits vectorised or not.
//
// Each pair writes the force on its owner i once, at its own index k (zero when apart): the
// particle pass adds it to the owner and subtracts it from the partner (sum_pair_forces); both
// disks get the same F_t, so the same torque sign. When kCommit, the tangential history is updated
// (and dropped for pairs that are apart). When kMeasure, the quantities that observables are
// reduced from are stored as well. kStatic is the minimiser's law (below).

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "dem/Box.h"
#include "dem/ContactLaw.h"

namespace fj::dem {

enum PairState : std::uint8_t { kApart = 0, kStuck = 1, kSliding = 2 };

struct PairInputs {
  const double* x;
  const double* y;
  const double* vx;  // peculiar velocity p / m
  const double* vy;
  const double* radius_spin;  // (d/2) w
  const std::uint32_t* owner;
  const std::uint32_t* partner;
  const double* reach;  // (d_i + d_j)/2 of each pair, stored at build: one load, not two gathers
  double L, offset, strain_rate, dt;  // offset: reduced Lees-Edwards offset
  ContactLaw law;
};

struct PairOutputs {
  double* pair_fx;  // F of each pair on its owner (the partner's is -F)
  double* pair_fy;
  double* pair_ft;  // tangential force along t, the same for both disks
  double* delta;
  // Stored only when measuring.
  double *dx, *dy, *xi, *vn, *vt, *delta_old;
  std::uint8_t* state;
};

// kStatic: the law at rest of a minimiser, evaluate_static() (ContactLaw.h), with slide = v_t dt.
template <bool kCommit, bool kMeasure, bool kStatic = false>
inline void pair_forces(const PairInputs& in, const PairOutputs& out, std::size_t begin,
                        std::size_t end) {
  const double L = in.L, half = 0.5 * in.L, off = in.offset, rate = in.strain_rate, dt = in.dt;
  const ContactLaw law = in.law;
  const double* __restrict x = in.x;
  const double* __restrict y = in.y;
  const double* __restrict vx = in.vx;
  const double* __restrict vy = in.vy;
  const double* __restrict rw = in.radius_spin;
  const std::uint32_t* __restrict owner = in.owner;
  const std::uint32_t* __restrict partner = in.partner;
  const double* __restrict reach_of = in.reach;
  double* __restrict pfx = out.pair_fx;
  double* __restrict pfy = out.pair_fy;
  double* __restrict pft = out.pair_ft;
  double* __restrict delta = out.delta;

#pragma omp simd
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t i = owner[k], j = partner[k];
    double dx = x[i] - x[j], dy = y[i] - y[j];
    Box::image(dx, dy, L, half, off);  // the Lees-Edwards minimum image

    const double reach = reach_of[k];
    const double r2 = dx * dx + dy * dy;
    const bool touching = r2 < reach * reach;
    const double r = std::sqrt(r2);
    const double inv_r = 1.0 / (r > 0.0 ? r : 1.0);  // coincident centres: n = 0, no force
    const double nx = dx * inv_r, ny = dy * inv_r;
    const double xi = reach - r;
    const double ux = vx[i] - vx[j] + rate * dy;  // lab-frame relative velocity
    const double uy = vy[i] - vy[j];
    const double vn = ux * nx + uy * ny;
    const double vt = uy * nx - ux * ny - (rw[i] + rw[j]);

    const double d_old = delta[k];
    double d = d_old;
    const ContactForce f =
        kStatic ? evaluate_static(law, xi, vt * dt, d) : evaluate(law, xi, vn, vt, d, dt);
    const double fx = touching ? f.fn * nx - f.ft * ny : 0.0;
    const double fy = touching ? f.fn * ny + f.ft * nx : 0.0;
    const double ft = touching ? f.ft : 0.0;
    pfx[k] = fx;
    pfy[k] = fy;
    pft[k] = ft;
    if constexpr (kCommit) delta[k] = touching ? d : 0.0;
    if constexpr (kMeasure) {
      out.dx[k] = dx;
      out.dy[k] = dy;
      out.xi[k] = xi;
      out.vn[k] = vn;
      out.vt[k] = vt;
      out.delta_old[k] = d_old;
      out.state[k] = touching ? (f.sliding ? kSliding : kStuck) : kApart;
    }
  }
}

// The net force and the sum of F_t on particles [begin, end), into f*[i - begin]: +F of the pairs
// each owns, in row order, then -F of those it is the partner of, in the order of k. The order
// is the list's alone, so the sums do not depend on the thread count.
inline void sum_pair_forces(const std::uint32_t* row_start, const std::uint32_t* partnered_start,
                            const std::uint32_t* partnered, const double* pfx, const double* pfy,
                            const double* pft, std::size_t begin, std::size_t end, double* fx,
                            double* fy, double* ft) {
  for (std::size_t i = begin; i < end; ++i) {
    double sx = 0.0, sy = 0.0, st = 0.0;
    for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k) {
      sx += pfx[k];
      sy += pfy[k];
      st += pft[k];
    }
    for (std::uint32_t q = partnered_start[i]; q < partnered_start[i + 1]; ++q) {
      const std::uint32_t k = partnered[q];
      sx -= pfx[k];
      sy -= pfy[k];
      st += pft[k];
    }
    fx[i - begin] = sx;
    fy[i - begin] = sy;
    ft[i - begin] = st;
  }
}

}  // namespace fj::dem
