#include "dem/Simulation.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fj::dem {

namespace {
constexpr std::size_t kBlock = 64;  // particles per reduction block; fixed, so sums are too
std::size_t block_count(std::size_t n) { return (n + kBlock - 1) / kBlock; }
}  // namespace

Simulation::Simulation(SystemState state, ContactLaw law, ShearProtocol shear,
                       IntegratorSettings settings)
    : p_(std::move(state.particles)),
      box_(state.box),
      law_(law),
      shear_(shear),
      settings_(settings),
      list_(settings.skin) {
  const std::size_t n = p_.size();
  for (auto* v : {&p_.y, &p_.px, &p_.py, &p_.spin, &p_.diameter, &p_.mass, &p_.inertia})
    if (v->size() != n) throw std::invalid_argument("particle arrays of unequal length");
  if (!(settings_.dt > 0.0)) throw std::invalid_argument("dt must be > 0");
  if (!(box_.L > 0.0)) throw std::invalid_argument("box side L must be > 0");
  threads_ = settings_.threads > 0 ? settings_.threads : omp_get_max_threads();

  // Continue on the state's own time grid when the step is the same.
  if (state.dt == settings_.dt) {
    t0_ = state.time_origin;
    steps_ = state.step;
  } else {
    t0_ = state.time();
  }
  if (shear_.active()) box_.strain = shear_.strain(time());
  for (std::size_t i = 0; i < n; ++i) Box::wrap(p_.x[i], p_.y[i], box_.L, box_.reduced_offset());

  refresh_kinematics();
  rebuild();
  for (const Contact& c : state.contacts) {
    const std::ptrdiff_t k = list_.find(c.i, c.j);
    if (k < 0)
      throw std::invalid_argument("state lists a contact (" + std::to_string(c.i) + ", " +
                                  std::to_string(c.j) + ") between disks that are not in reach");
    list_.delta[static_cast<std::size_t>(k)] = c.delta;
  }
}

void Simulation::refresh_kinematics() {
  const std::size_t n = p_.size();
  inv_mass_.resize(n);
  inv_inertia_.resize(n);
  radius_.resize(n);
  kin_.resize(n);
  row_fx_.resize(n);
  row_fy_.resize(n);
  row_ft_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    inv_mass_[i] = 1.0 / p_.mass[i];
    inv_inertia_[i] = 1.0 / p_.inertia[i];
    radius_[i] = 0.5 * p_.diameter[i];
    kin_[i] = {p_.x[i], p_.y[i], p_.px[i] * inv_mass_[i], p_.py[i] * inv_mass_[i],
               radius_[i], radius_[i] * p_.spin[i], 0.0, 0.0};
  }
  pair_sums_.resize(block_count(n));
  particle_sums_.resize(block_count(n));
  dirty_ = false;
}

void Simulation::rebuild() {
  list_.build(p_, box_);
  const std::size_t m = list_.pair_count();
  pair_fx_.assign(m, 0.0);
  pair_fy_.assign(m, 0.0);
  pair_ft_.assign(m, 0.0);
  max_disp_ = 0.0;
}

void Simulation::set_time(double t) {
  t0_ = t;
  steps_ = 0;
  if (shear_.active()) box_.strain = shear_.strain(t);
}

void Simulation::rescale(double s) {
  if (!(s > 0.0)) throw std::invalid_argument("rescale factor must be > 0");
  box_.L *= s;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    p_.x[i] *= s;
    p_.y[i] *= s;
    Box::wrap(p_.x[i], p_.y[i], box_.L, box_.reduced_offset());
  }
  refresh_kinematics();
  rebuild();
}

// The pair loop: one pass over the rows of the half list. For each listed pair it stores the
// force on i (zero when apart) and, when kCommit, the updated tangential history.
template <bool kCommit>
void Simulation::pair_forces(double strain_rate, std::vector<PairSums>& sums) {
  const std::size_t n = p_.size();
  const std::size_t nb = block_count(n);
  const double L = box_.L, off = box_.reduced_offset(), dt = settings_.dt;
  const ContactLaw law = law_;
  const Kinematics* kin = kin_.data();
  const std::uint32_t* start = list_.row_start.data();
  const std::uint32_t* nbr = list_.neighbour.data();
  double* delta = list_.delta.data();
  double *pfx = pair_fx_.data(), *pfy = pair_fy_.data(), *pft = pair_ft_.data();

#pragma omp for schedule(static)
  for (std::size_t b = 0; b < nb; ++b) {
    PairSums s;
    const std::size_t end = std::min(n, (b + 1) * kBlock);
    for (std::size_t i = b * kBlock; i < end; ++i) {
      const Kinematics ki = kin[i];
      double fxi = 0.0, fyi = 0.0, fti = 0.0;
      for (std::uint32_t k = start[i]; k < start[i + 1]; ++k) {
        const Kinematics& kj = kin[nbr[k]];
        double dx = ki.x - kj.x, dy = ki.y - kj.y;
        Box::minimum_image(dx, dy, L, off);
        const double reach = ki.radius + kj.radius;
        const double r2 = dx * dx + dy * dy;
        if (!(r2 < reach * reach)) {  // apart: no force, and the contact's history is dropped
          pfx[k] = pfy[k] = pft[k] = 0.0;
          if (kCommit && delta[k] != 0.0) {
            s.broken += 0.5 * law.kt * delta[k] * delta[k];
            delta[k] = 0.0;
          }
          continue;
        }
        const double r = std::sqrt(r2);
        const double inv_r = r > 0.0 ? 1.0 / r : 0.0;
        const double nx = dx * inv_r, ny = dy * inv_r;
        const double xi = reach - r;
        const double ux = ki.vx - kj.vx + strain_rate * dy;  // lab-frame relative velocity
        const double uy = ki.vy - kj.vy;
        const double vn = ux * nx + uy * ny;
        const double vt = uy * nx - ux * ny - (ki.radius_spin + kj.radius_spin);
        const double delta_old = delta[k];
        double d = delta_old;
        const ContactForce f = evaluate(law, xi, vn, vt, d, dt);
        if (kCommit) delta[k] = d;

        const double fx = f.fn * nx - f.ft * ny;
        const double fy = f.fn * ny + f.ft * nx;
        pfx[k] = fx;
        pfy[k] = fy;
        pft[k] = f.ft;
        fxi += fx;
        fyi += fy;
        fti += f.ft;

        s.wxx += dx * fx;
        s.wxy += dx * fy;
        s.wyx += dy * fx;
        s.wyy += dy * fy;
        s.elastic_normal += 0.5 * law.kn * xi * xi;
        s.elastic_tangential += 0.5 * law.kt * delta_old * delta_old;
        s.dashpot_power += law.eta_n * vn * vn;
        if (f.sliding)
          s.slip_power -= f.ft * vt;
        else if (law.frictional())
          s.dashpot_power += law.eta_t * vt * vt;
        ++s.contacts;
        s.sliding += f.sliding ? 1u : 0u;
      }
      row_fx_[i] = fxi;
      row_fy_[i] = fyi;
      row_ft_[i] = fti;
    }
    sums[b] = s;
  }
}

void Simulation::step() {
  if (dirty_) refresh_kinematics();
  if (list_.stale(max_disp_, box_)) rebuild();

  const std::size_t n = p_.size();
  const std::size_t nb = block_count(n);
  const double dt = settings_.dt, L = box_.L;
  const double t = time();
  const double rate = shear_.active() ? shear_.rate(t) : 0.0;
  const double t_next = t0_ + static_cast<double>(steps_ + 1) * dt;
  const double strain_next = shear_.active() ? shear_.strain(t_next) : box_.strain;
  const double dgamma = strain_next - box_.strain;
  const double off_next = Box{L, strain_next}.reduced_offset();

  const std::uint32_t* col_start = list_.col_start.data();
  const std::uint32_t* col_pair = list_.col_pair.data();
  const double* x_ref = list_.x_ref.data();
  const double* y_ref = list_.y_ref.data();

#pragma omp parallel num_threads(threads_)
  {
    pair_forces<true>(rate, pair_sums_);  // ends with a barrier

#pragma omp for schedule(static)
    for (std::size_t b = 0; b < nb; ++b) {
      ParticleSums s;
      const std::size_t end = std::min(n, (b + 1) * kBlock);
      for (std::size_t i = b * kBlock; i < end; ++i) {
        double fx = row_fx_[i], fy = row_fy_[i], ft = row_ft_[i];
        for (std::uint32_t c = col_start[i]; c < col_start[i + 1]; ++c) {
          const std::uint32_t k = col_pair[c];
          fx -= pair_fx_[k];
          fy -= pair_fy_[k];
          ft += pair_ft_[k];  // same tangential scalar, same torque sign on both disks
        }
        const double torque = -radius_[i] * ft;
        const double inv_m = inv_mass_[i];

        const double py0 = p_.py[i], px0 = p_.px[i], w0 = p_.spin[i];
        const double py1 = py0 + dt * fy;
        const double px1 = px0 + dt * (fx - rate * 0.5 * (py0 + py1));
        const double w1 = w0 + dt * torque * inv_inertia_[i];
        const double vx = px1 * inv_m, vy = py1 * inv_m;
        const double y0 = p_.y[i];
        double y1 = y0 + dt * vy;
        double x1 = p_.x[i] + dt * vx + dgamma * 0.5 * (y0 + y1);
        Box::wrap(x1, y1, L, off_next);

        p_.x[i] = x1;
        p_.y[i] = y1;
        p_.px[i] = px1;
        p_.py[i] = py1;
        p_.spin[i] = w1;
        kin_[i] = {x1, y1, vx, vy, radius_[i], radius_[i] * w1, 0.0, 0.0};

        const double pxm = 0.5 * (px0 + px1), pym = 0.5 * (py0 + py1), wm = 0.5 * (w0 + w1);
        s.kxx += pxm * pxm * inv_m;
        s.kxy += pxm * pym * inv_m;
        s.kyy += pym * pym * inv_m;
        s.translational += 0.5 * (pxm * pxm + pym * pym) * inv_m;
        s.rotational += 0.5 * p_.inertia[i] * wm * wm;

        double ddx = x1 - x_ref[i], ddy = y1 - y_ref[i];
        Box::minimum_image(ddx, ddy, L, off_next);
        s.max_disp2 = std::max(s.max_disp2, ddx * ddx + ddy * ddy);
      }
      particle_sums_[b] = s;
    }
  }

  StepSample m;
  m.time = t;
  m.strain = box_.strain;
  m.strain_rate = rate;
  for (const PairSums& s : pair_sums_) {
    m.wxx += s.wxx;
    m.wxy += s.wxy;
    m.wyx += s.wyx;
    m.wyy += s.wyy;
    m.elastic_normal += s.elastic_normal;
    m.elastic_tangential += s.elastic_tangential;
    m.dashpot_power += s.dashpot_power;
    m.slip_power += s.slip_power;
    m.broken_spring_energy += s.broken;
    m.contacts += s.contacts;
    m.sliding += s.sliding;
  }
  double max_disp2 = 0.0;
  for (const ParticleSums& s : particle_sums_) {
    m.kxx += s.kxx;
    m.kxy += s.kxy;
    m.kyy += s.kyy;
    m.kinetic_translational += s.translational;
    m.kinetic_rotational += s.rotational;
    max_disp2 = std::max(max_disp2, s.max_disp2);
  }
  sample_ = m;
  max_disp_ = std::sqrt(max_disp2);
  box_.strain = strain_next;
  ++steps_;
}

void Simulation::run(std::uint64_t steps) {
  for (std::uint64_t s = 0; s < steps; ++s) step();
}

void Simulation::compute_forces(std::vector<double>& fx, std::vector<double>& fy,
                                std::vector<double>& torque) {
  if (dirty_) refresh_kinematics();
  if (list_.stale(max_disp_, box_)) rebuild();
  const std::size_t n = p_.size();
  std::vector<PairSums> scratch(block_count(n));
  const double rate = shear_.active() ? shear_.rate(time()) : 0.0;
#pragma omp parallel num_threads(threads_)
  pair_forces<false>(rate, scratch);
  fx.assign(n, 0.0);
  fy.assign(n, 0.0);
  torque.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double ft = row_ft_[i];
    fx[i] = row_fx_[i];
    fy[i] = row_fy_[i];
    for (std::uint32_t c = list_.col_start[i]; c < list_.col_start[i + 1]; ++c) {
      const std::uint32_t k = list_.col_pair[c];
      fx[i] -= pair_fx_[k];
      fy[i] -= pair_fy_[k];
      ft += pair_ft_[k];
    }
    torque[i] = -radius_[i] * ft;
  }
}

SystemState Simulation::state() const {
  SystemState s;
  s.particles = p_;
  s.box = box_;
  s.dt = settings_.dt;
  s.time_origin = t0_;
  s.step = steps_;
  const double L = box_.L, off = box_.reduced_offset();
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (std::uint32_t k = list_.row_start[i]; k < list_.row_start[i + 1]; ++k) {
      const std::uint32_t j = list_.neighbour[k];
      double dx = p_.x[i] - p_.x[j], dy = p_.y[i] - p_.y[j];
      Box::minimum_image(dx, dy, L, off);
      const double reach = radius_[i] + radius_[j];
      if (dx * dx + dy * dy < reach * reach)
        s.contacts.push_back({std::min(static_cast<std::uint32_t>(i), j),
                              std::max(static_cast<std::uint32_t>(i), j), list_.delta[k]});
    }
  }
  std::sort(s.contacts.begin(), s.contacts.end(), [](const Contact& a, const Contact& b) {
    return a.i != b.i ? a.i < b.i : a.j < b.j;
  });
  return s;
}

std::size_t Simulation::bytes() const {
  auto vec = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return vec(p_.x) + vec(p_.y) + vec(p_.px) + vec(p_.py) + vec(p_.spin) + vec(p_.diameter) +
         vec(p_.mass) + vec(p_.inertia) + vec(inv_mass_) + vec(inv_inertia_) + vec(radius_) +
         vec(kin_) + vec(pair_fx_) + vec(pair_fy_) + vec(pair_ft_) + vec(row_fx_) + vec(row_fy_) +
         vec(row_ft_) + vec(pair_sums_) + vec(particle_sums_) + list_.bytes();
}

}  // namespace fj::dem
