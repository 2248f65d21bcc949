#pragma once
// The linearisation of one contact (SPEC §7, docs/linear.md): read this file beside SPEC §2.
//
// The local variables of a contact (i, j) are w = (u_ix, u_iy, theta_i, u_jx, u_jy, theta_j) and
// the strain gamma, column kStrain. Every quantity below is a row over them, its change being
// row . (w, gamma). With Delta = u_i - u_j + gamma r_ij,y x_hat (the affine part image-corrected):
//
//   normal      n.Delta                          = -d xi
//   transverse  t.Delta                          (d n = (t.Delta / r) t, d t = -(t.Delta / r) n)
//   tangential  t.Delta - (d_i theta_i + d_j theta_j)/2   = d delta, the integral of v_t
//   ft          d F_t: -k_t d delta when stuck; mu k_n d xi sign(-delta) when sliding
//   fx, fy      d F_ij = -k_n (n.Delta) n + (F_n/r)(t.Delta) t - (F_t/r)(t.Delta) n + (d F_t) t
//   stress      d sigma_xy = -(1/L^2) [Delta_x F_ij,y + r_ij,x dF_ij,y]
//
// The force on j is -F_ij; the torques are T_i = -(d_i/2) F_t and T_j = -(d_j/2) F_t, so their
// changes are -(d_i/2) ft and -(d_j/2) ft.

#include <array>
#include <cstddef>

#include "dem/ContactLaw.h"
#include "linear/ContactNetwork.h"

namespace fj::linear {

inline constexpr std::size_t kLocal = 7;    // six local unknowns and the strain
inline constexpr std::size_t kStrain = 6;   // the strain's column
using Row = std::array<double, kLocal>;

struct ContactRows {
  Row normal, transverse, tangential;
  Row ft, fx, fy;
  Row stress;
};

inline ContactRows contact_rows(const NetworkContact& c, const dem::ContactLaw& law,
                                double radius_i, double radius_j, double L) {
  const double nx = c.nx, ny = c.ny, tx = -c.ny, ty = c.nx;
  ContactRows k{};
  k.normal = {nx, ny, 0.0, -nx, -ny, 0.0, nx * c.ry};
  k.transverse = {tx, ty, 0.0, -tx, -ty, 0.0, tx * c.ry};
  k.tangential = k.transverse;
  k.tangential[2] = -radius_i;
  k.tangential[5] = -radius_j;
  const bool friction = law.frictional();
  const double fn_r = c.fn / c.r, ft_r = c.ft / c.r;
  const Row dx = {1.0, 0.0, 0.0, -1.0, 0.0, 0.0, c.ry};  // Delta_x
  const double fy_static = c.fn * ny + c.ft * ty;
  for (std::size_t l = 0; l < kLocal; ++l) {
    k.ft[l] = !friction    ? 0.0
              : c.sliding ? -law.mu * law.kn * c.slip_sign * k.normal[l]
                          : -law.kt * k.tangential[l];
    const double along_n = -law.kn * k.normal[l] - ft_r * k.transverse[l];
    const double along_t = fn_r * k.transverse[l] + k.ft[l];
    k.fx[l] = nx * along_n + tx * along_t;
    k.fy[l] = ny * along_n + ty * along_t;
    k.stress[l] = -(fy_static * dx[l] + c.rx * k.fy[l]) / (L * L);
  }
  return k;
}

}  // namespace fj::linear
