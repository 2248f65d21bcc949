#include "dem/Simulation.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "dem/Leapfrog.h"
#include "dem/ThreadPinning.h"
#include "dem/PairForces.h"
#include "dem/ReductionBlocks.h"

namespace fj::dem {

namespace {
using reduction::BlockRange;
using reduction::kPairBlock;
using reduction::kParticleBlock;
std::size_t blocks(std::size_t n, std::size_t block) { return reduction::count(n, block); }
BlockRange blocks_of_this_thread(std::size_t items, std::size_t block) {
  return reduction::of_this_thread(items, block);
}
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
  if (!(law_.kn > 0.0) || !(law_.eta_n >= 0.0) || !(law_.mu >= 0.0) ||
      (law_.frictional() && (!(law_.kt > 0.0) || !(law_.eta_t >= 0.0))))
    throw std::invalid_argument("contact law needs kn > 0, eta_n >= 0, mu >= 0, and with friction "
                                "kt > 0, eta_t >= 0");
  threads_ = settings_.threads > 0 ? settings_.threads : omp_get_max_threads();
  if (settings_.pin_threads) pin_openmp_threads(threads_);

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
  for (auto* v : {&inv_mass_, &inv_inertia_, &radius_, &vx_, &vy_, &radius_spin_}) v->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    inv_mass_[i] = 1.0 / p_.mass[i];
    inv_inertia_[i] = 1.0 / p_.inertia[i];
    radius_[i] = 0.5 * p_.diameter[i];
    vx_[i] = p_.px[i] * inv_mass_[i];
    vy_[i] = p_.py[i] * inv_mass_[i];
    radius_spin_[i] = radius_[i] * p_.spin[i];
  }
  particle_sums_.resize(blocks(n, kParticleBlock));
  dirty_ = false;
}

void Simulation::rebuild() {
  list_.build(p_, box_);
  resize_pair_buffers(!m_state_.empty());
  max_disp_ = 0.0;
}

// The displacement bookkeeping knows only the steps' own moves, so an edit rebuilds the list.
void Simulation::apply_edits() {
  if (!dirty_) return;
  refresh_kinematics();
  rebuild();
}

void Simulation::resize_pair_buffers(bool measure) {
  const std::size_t m = list_.pair_count();
  for (auto* v : {&pair_fx_, &pair_fy_, &pair_ft_}) v->assign(m, 0.0);
  if (measure) {
    for (auto* v : {&m_dx_, &m_dy_, &m_xi_, &m_vn_, &m_vt_, &m_delta_old_}) v->assign(m, 0.0);
    m_state_.assign(m, kApart);
  }
  pair_sums_.resize(blocks(m, kPairBlock));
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

template <bool kCommit, bool kMeasure, bool kStatic>
void Simulation::pair_loop(const ContactLaw& law, double dt, double strain_rate, double offset) {
  const PairInputs in{p_.x.data(),        p_.y.data(),           vx_.data(),
                      vy_.data(),         radius_spin_.data(),
                      list_.owner_of.data(), list_.partner.data(), list_.reach.data(), box_.L,
                      offset,                strain_rate,        dt,
                      law};
  const PairOutputs out{pair_fx_.data(), pair_fy_.data(),  pair_ft_.data(),      list_.delta.data(),
                        m_dx_.data(),    m_dy_.data(),     m_xi_.data(),         m_vn_.data(),
                        m_vt_.data(),    m_delta_old_.data(), m_state_.data()};
  const std::size_t m = list_.pair_count();
  const BlockRange mine = blocks_of_this_thread(m, kPairBlock);
  for (std::size_t b = mine.first; b < mine.last; ++b) {
    const std::size_t begin = b * kPairBlock, end = std::min(m, begin + kPairBlock);
    pair_forces<kCommit, kMeasure, kStatic>(in, out, begin, end);
    if constexpr (kMeasure) pair_sums_[b] = reduce_pairs(begin, end);
  }
#pragma omp barrier
}

// SimulationFire.cpp runs the pair loop on the law at rest.
template void Simulation::pair_loop<true, false, true>(const ContactLaw&, double, double, double);

// The contact observables of pairs [begin, end), from the pair loop's measurement scratch.
Simulation::PairSums Simulation::reduce_pairs(std::size_t begin, std::size_t end) const {
  PairSums s;
  const ContactLaw& law = law_;
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint8_t state = m_state_[k];
    if (state == kApart) {
      s.broken += 0.5 * law.kt * m_delta_old_[k] * m_delta_old_[k];
      continue;
    }
    const double fx = pair_fx_[k], fy = pair_fy_[k], dx = m_dx_[k], dy = m_dy_[k];
    s.wxx += dx * fx;
    s.wxy += dx * fy;
    s.wyx += dy * fx;
    s.wyy += dy * fy;
    s.elastic_normal += 0.5 * law.kn * m_xi_[k] * m_xi_[k];
    s.elastic_tangential += 0.5 * law.kt * m_delta_old_[k] * m_delta_old_[k];
    s.dashpot_power += law.eta_n * m_vn_[k] * m_vn_[k];
    if (state == kSliding)
      s.slip_power -= pair_ft_[k] * m_vt_[k];
    else if (law.frictional())
      s.dashpot_power += law.eta_t * m_vt_[k] * m_vt_[k];
    ++s.contacts;
    s.sliding += state == kSliding ? 1u : 0u;
  }
  return s;
}

void Simulation::sum_forces(std::size_t begin, std::size_t end, double* fx, double* fy,
                            double* ft) const {
  sum_pair_forces(list_.row_start.data(), list_.partnered_start.data(), list_.partnered.data(),
                  pair_fx_.data(), pair_fy_.data(), pair_ft_.data(), begin, end, fx, fy, ft);
}

void Simulation::step(bool measure) { advance(1, measure ? 1 : 0, nullptr); }

void Simulation::run(std::uint64_t steps, std::uint64_t measure_every) {
  advance(steps, measure_every, nullptr);
}

std::uint64_t Simulation::run_until(std::uint64_t max_steps, std::uint64_t measure_every,
                                    const std::function<bool(const StepSample&)>& done) {
  return advance(max_steps, measure_every, &done);
}

// The particle pass of one step for blocks of particles, inside the parallel region: gather the
// pair forces (sum_forces), kick and drift, and the block sums of the kinetic observables and
// displacements.
void Simulation::particle_pass(const LeapfrogStep& lf) {
  const std::size_t n = p_.size();
  const BlockRange mine = blocks_of_this_thread(n, kParticleBlock);
  const double* x_ref = list_.x_ref.data();
  const double* y_ref = list_.y_ref.data();
  const ParticleView view{p_.x.data(),    p_.y.data(),      p_.px.data(),  p_.py.data(),
                          p_.spin.data(), vx_.data(),       vy_.data(),    radius_spin_.data(),
                          radius_.data(), inv_mass_.data(), inv_inertia_.data()};
  for (std::size_t b = mine.first; b < mine.last; ++b) {
    ParticleSums s;
    const std::size_t begin = b * kParticleBlock, end = std::min(n, begin + kParticleBlock);
    double bfx[kParticleBlock], bfy[kParticleBlock], bft[kParticleBlock];
    sum_forces(begin, end, bfx, bfy, bft);
    double pxm[kParticleBlock], pym[kParticleBlock], wm[kParticleBlock];
    leapfrog(view, lf, begin, end, bfx, bfy, bft, pxm, pym, wm);
    for (std::size_t i = begin; i < end; ++i) {
      const std::size_t k = i - begin;
      const double inv_m = inv_mass_[i];
      s.kxx += pxm[k] * pxm[k] * inv_m;
      s.kxy += pxm[k] * pym[k] * inv_m;
      s.kyy += pym[k] * pym[k] * inv_m;
      s.translational += 0.5 * (pxm[k] * pxm[k] + pym[k] * pym[k]) * inv_m;
      s.rotational += 0.5 * p_.inertia[i] * wm[k] * wm[k];
      double ddx = p_.x[i] - x_ref[i], ddy = p_.y[i] - y_ref[i];
      Box::minimum_image(ddx, ddy, lf.L, lf.offset_next);
      s.max_disp2 = std::max(s.max_disp2, ddx * ddx + ddy * ddy);
    }
    particle_sums_[b] = s;
  }
#pragma omp barrier
}

// The sample of the step just done, from the block sums, in block order.
StepSample Simulation::collect(bool measure, double t, double strain, double rate,
                               double& max_disp) const {
  StepSample m;
  m.time = t;
  m.strain = strain;
  m.strain_rate = rate;
  m.measured = measure;
  if (measure) {
    add_pair_sums(m);
  } else {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    m.wxx = m.wxy = m.wyx = m.wyy = nan;
    m.elastic_normal = m.elastic_tangential = m.dashpot_power = m.slip_power = nan;
    m.broken_spring_energy = nan;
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
  max_disp = std::sqrt(max_disp2);
  return m;
}

// Many steps in one parallel region. Per step there are two barriers (after the pair loop and
// after the particle pass); the bookkeeping in between is done by every thread on its own copy
// of the clock, from the same block sums, so all threads take the same decisions (rebuild,
// stop) without a third. Rebuilds run on one thread.
std::uint64_t Simulation::advance(std::uint64_t steps, std::uint64_t measure_every,
                                  const std::function<bool(const StepSample&)>* done) {
  apply_edits();
  if (steps == 0) return 0;
  const bool any_measure = measure_every != 0 && measure_every <= steps;
  if (any_measure && m_state_.size() != list_.pair_count()) resize_pair_buffers(true);
  std::uint64_t taken = 0;
  // Decided before the region: inside, the list is rewritten by one thread while another may
  // still be deciding whether to rebuild, so the decisions read only copies.
  const bool stale_at_start = list_.stale(max_disp_, box_);
  const double offset_ref_at_start = list_.offset_ref;

#pragma omp parallel num_threads(threads_)
  {
    std::uint64_t step = steps_;
    double strain = box_.strain, max_disp = max_disp_;
    const double dt = settings_.dt, L = box_.L;
    bool list_stale = stale_at_start;
    double offset_ref = offset_ref_at_start;
    for (std::uint64_t s = 1; s <= steps; ++s) {
      const bool measure = measure_every != 0 && s % measure_every == 0;
      if (list_stale) {
#pragma omp single
        {
          box_.strain = strain;
          rebuild();
          if (any_measure) resize_pair_buffers(true);
        }
        offset_ref = list_.offset_ref;  // after the single's barrier
        max_disp = 0.0;
      }
      const double t = t0_ + static_cast<double>(step) * dt;
      const double t_next = t0_ + static_cast<double>(step + 1) * dt;
      const double rate = shear_.active() ? shear_.rate(t) : 0.0;
      const double strain_next = shear_.active() ? shear_.strain(t_next) : strain;
      const double offset = Box{L, strain}.reduced_offset();
      const LeapfrogStep lf{dt, rate, strain_next - strain, L, Box{L, strain_next}.reduced_offset()};

      if (measure)
        pair_loop<true, true>(rate, offset);
      else
        pair_loop<true, false>(rate, offset);  // both end with a barrier
      particle_pass(lf);                       // ends with a barrier

      const StepSample m = collect(measure, t, strain, rate, max_disp);
      strain = strain_next;
      ++step;
      list_stale = list_.stale(max_disp, strain * L, offset_ref);
#pragma omp master
      {
        sample_ = m;
        taken = s;
      }
      // The next pair loop overwrites the pair sums that collect() just read.
      if (measure) {
#pragma omp barrier
      }
      if (done && (*done)(m)) break;
    }
#pragma omp master
    {
      steps_ = step;
      box_.strain = strain;
      max_disp_ = max_disp;
    }
  }
  return taken;
}

void Simulation::add_pair_sums(StepSample& m) const {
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
}

StepSample Simulation::measure() {
  apply_edits();
  if (list_.stale(max_disp_, box_)) rebuild();
  if (m_state_.size() != list_.pair_count()) resize_pair_buffers(true);
  StepSample m;
  m.time = time();
  m.strain = box_.strain;
  m.strain_rate = shear_.active() ? shear_.rate(m.time) : 0.0;
  m.measured = true;
#pragma omp parallel num_threads(threads_)
  pair_loop<false, true>(m.strain_rate, box_.reduced_offset());
  add_pair_sums(m);
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const double px = p_.px[i], py = p_.py[i], inv_m = inv_mass_[i];
    m.kxx += px * px * inv_m;
    m.kxy += px * py * inv_m;
    m.kyy += py * py * inv_m;
    m.kinetic_translational += 0.5 * (px * px + py * py) * inv_m;
    m.kinetic_rotational += 0.5 * p_.inertia[i] * p_.spin[i] * p_.spin[i];
  }
  return m;
}


void Simulation::compute_forces(std::vector<double>& fx, std::vector<double>& fy,
                                std::vector<double>& torque) {
  apply_edits();
  if (list_.stale(max_disp_, box_)) rebuild();
  const std::size_t n = p_.size();
  const double rate = shear_.active() ? shear_.rate(time()) : 0.0;
#pragma omp parallel num_threads(threads_)
  pair_loop<false, false>(rate, box_.reduced_offset());
  fx.resize(n);  // sum_forces writes every element
  fy.resize(n);
  torque.resize(n);
  sum_forces(0, n, fx.data(), fy.data(), torque.data());
  for (std::size_t i = 0; i < n; ++i) torque[i] = -radius_[i] * torque[i];
}

SystemState Simulation::state() const { return state_with(false); }

SystemState Simulation::resume_state() const { return state_with(true); }

SystemState Simulation::state_with(bool every_spring) const {
  SystemState s;
  s.particles = p_;
  s.box = box_;
  s.dt = settings_.dt;
  s.time_origin = t0_;
  s.step = steps_;
  const double L = box_.L, off = box_.reduced_offset();
  for (std::size_t k = 0; k < list_.pair_count(); ++k) {
    const std::uint32_t i = list_.owner_of[k], j = list_.partner[k];
    double dx = p_.x[i] - p_.x[j], dy = p_.y[i] - p_.y[j];
    Box::minimum_image(dx, dy, L, off);
    const double reach = radius_[i] + radius_[j];
    const bool overlapping = dx * dx + dy * dy < reach * reach;
    if (overlapping || (every_spring && list_.delta[k] != 0.0))
      s.contacts.push_back({std::min(i, j), std::max(i, j), list_.delta[k]});
  }
  std::sort(s.contacts.begin(), s.contacts.end(), [](const Contact& a, const Contact& b) {
    return a.i != b.i ? a.i < b.i : a.j < b.j;
  });
  return s;
}

std::size_t Simulation::bytes() const {
  auto vec = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  std::size_t b = vec(p_.x) + vec(p_.y) + vec(p_.px) + vec(p_.py) + vec(p_.spin) +
                  vec(p_.diameter) + vec(p_.mass) + vec(p_.inertia);
  for (const auto* v : {&inv_mass_, &inv_inertia_, &radius_, &vx_, &vy_, &radius_spin_,
                        &pair_fx_, &pair_fy_, &pair_ft_, &m_dx_, &m_dy_, &m_xi_, &m_vn_, &m_vt_,
                        &m_delta_old_})
    b += vec(*v);
  return b + vec(m_state_) + vec(pair_sums_) + vec(particle_sums_) + list_.bytes();
}

}  // namespace fj::dem
