#pragma once
// SLLOD + Lees-Edwards dynamics of frictional disks, integrated by leapfrog (SPEC §3).
//
// One step, from positions x_n, half-step momenta p_{n-1/2}, spins w_{n-1/2}, time t_n:
//   1. rebuild the neighbour list if it may miss a contact;
//   2. pair forces at x_n with the lab-frame relative velocities of the half-step momenta
//      (velocity-dependent forces lag by dt/2, as in LAMMPS' velocity Verlet); the Lees-Edwards
//      offset is gamma(t_n) L and the streaming term of u_ij uses gammadot(t_n);
//   3. per particle: gather the pair forces in a fixed order, then kick and drift
//        p_y <- p_y + dt F_y
//        p_x <- p_x + dt (F_x - gammadot(t_n) (p_y_old + p_y_new)/2)     (SLLOD, time-centred)
//        w   <- w + dt T / I
//        y   <- y + dt p_y / m
//        x   <- x + dt p_x / m + (gamma(t_{n+1}) - gamma(t_n)) (y_old + y_new)/2
//      (the affine part of x moves by exactly the strain increment, so positions stay
//      consistent with the Lees-Edwards images), and wrap particles that left the box.
//
// Parallelism: OpenMP over fixed blocks of particles. The force on each particle is summed in
// an order set by the neighbour list alone, and every reduction is summed block by block in
// order, so the result is bitwise the same for any thread count.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "dem/ContactLaw.h"
#include "dem/Fire.h"
#include "dem/Leapfrog.h"
#include "dem/NeighbourList.h"
#include "dem/ShearProtocol.h"
#include "dem/SystemState.h"

namespace fj::dem {

struct IntegratorSettings {
  double dt = 0.05;   // tau
  double skin = 0.3;  // d0
  int threads = 0;    // 0: OpenMP's default
  bool pin_threads = true;  // with more than one thread, one CPU each (ThreadPinning.h)
};

// What a step measured at t_n (forces of x_n; momenta averaged over the step). The kinetic
// part is measured every step; the contact part only on measured steps and is NaN otherwise.
struct StepSample {
  double time = 0.0, strain = 0.0, strain_rate = 0.0;
  bool measured = false;  // contact part below filled in
  // Contact virial W_ab = sum over contacts r_ij,a F_ij,b (not symmetric when mu > 0).
  double wxx = 0.0, wxy = 0.0, wyx = 0.0, wyy = 0.0;
  double elastic_normal = 0.0;        // sum kn xi^2 / 2
  double elastic_tangential = 0.0;    // sum kt delta^2 / 2 (before this step's update)
  double dashpot_power = 0.0;         // sum eta_n v_n^2 + eta_t v_t^2 (stuck contacts)
  double slip_power = 0.0;            // sum -F_t v_t over sliding contacts
  double broken_spring_energy = 0.0;  // kt delta^2 / 2 of contacts that opened this step
  std::uint64_t contacts = 0, sliding = 0;
  // Kinetic tensor K_ab = sum_i p_i,a p_i,b / m_i, and kinetic energies.
  double kxx = 0.0, kxy = 0.0, kyy = 0.0;
  double kinetic_translational = 0.0;  // sum p^2 / 2m
  double kinetic_rotational = 0.0;     // sum I w^2 / 2
};

class Simulation {
 public:
  Simulation(SystemState state, ContactLaw law, ShearProtocol shear = {},
             IntegratorSettings settings = {});

  // One leapfrog step. `measure` also reduces the contact observables (stress, energies,
  // dissipation, contact counts) into sample(); the kinetic part is always measured.
  void step(bool measure = false);
  // `steps` steps, measuring every `measure_every`-th (0: none).
  void run(std::uint64_t steps, std::uint64_t measure_every = 0);
  // Steps until `done(sample)` holds after a step, at most max_steps; returns the steps taken.
  // `done` is called by every thread with the same sample, so it must only read its argument
  // and data that do not change during the run.
  std::uint64_t run_until(std::uint64_t max_steps, std::uint64_t measure_every,
                          const std::function<bool(const StepSample&)>& done);

  // The state: positions, half-step momenta and spins, box, time, and the history of every
  // pair now overlapping (a packing's contacts: Z and the stiffness matrix read them). A
  // Simulation made from it steps on bitwise identically.
  SystemState state() const;
  // The same with every spring the pairs still hold, also of a pair that touched at the last
  // force evaluation and has come apart since. Only this one continues bitwise after the
  // positions are moved by hand (rescale(): a compression step can press such a pair back into
  // contact, with its old spring); a checkpoint holds this one.
  SystemState resume_state() const;

  // The observables of the current state without advancing it or changing the history: the
  // contact part at the current positions and half-step velocities, the kinetic part from the
  // current (half-step) momenta.
  StepSample measure();

  // Forces and torques of the current configuration, without advancing or changing history.
  void compute_forces(std::vector<double>& fx, std::vector<double>& fy,
                      std::vector<double>& torque);

  // FIRE (Fire.h) on the law at rest, the springs and the Coulomb limit without the dashpots
  // (ContactLaw.h, evaluate_static): `iterations` iterations, each counted as one step of the
  // clock, at the current strain. The tangential springs take the relative tangential
  // displacement v_t dt of every drift while they stick, as in step(). It returns with the springs holding the
  // last drift as well, so state() is the minimiser's configuration exactly; the velocities are
  // FIRE's, not physical ones (halt() them before a state is saved). SimulationFire.cpp.
  void fire(FireState& state, const FireParameters& parameters, std::uint64_t iterations);
  // Every momentum and spin set to zero: the state at rest that a minimiser leaves.
  void halt();

  // Affine rescaling about the centre: L <- s L, r_i <- s r_i (the compression step).
  void rescale(double s);
  void set_shear(const ShearProtocol& shear) { shear_ = shear; }
  void set_time(double t);

  // Direct access for drivers and tests. Edits may move disks anywhere (or change them): the
  // next step, measure() or compute_forces() rebuilds the derived data and the neighbour list,
  // so no contact the new positions make is missed (a rebuild never changes a trajectory).
  Particles& mutable_particles() { dirty_ = true; return p_; }

  const Particles& particles() const { return p_; }
  const Box& box() const { return box_; }
  const ContactLaw& law() const { return law_; }
  const ShearProtocol& shear() const { return shear_; }
  const NeighbourList& neighbours() const { return list_; }
  const IntegratorSettings& settings() const { return settings_; }
  const StepSample& sample() const { return sample_; }
  double time() const { return t0_ + static_cast<double>(steps_) * settings_.dt; }
  std::uint64_t steps() const { return steps_; }
  int threads() const { return threads_; }

  // Heap bytes of the particle data, the kernel buffers and the neighbour list.
  std::size_t bytes() const;

 private:
  struct alignas(64) PairSums {  // one reduction block of pairs
    double wxx = 0, wxy = 0, wyx = 0, wyy = 0;
    double elastic_normal = 0, elastic_tangential = 0;
    double dashpot_power = 0, slip_power = 0, broken = 0;
    std::uint64_t contacts = 0, sliding = 0;
  };
  struct alignas(64) ParticleSums {  // one reduction block of particles
    double kxx = 0, kxy = 0, kyy = 0, translational = 0, rotational = 0, max_disp2 = 0;
  };

  SystemState state_with(bool every_spring) const;  // state(), resume_state()
  void refresh_kinematics();
  void rebuild();
  void apply_edits();  // after mutable_particles(): refresh_kinematics() and rebuild()
  void resize_pair_buffers(bool measure);
  std::uint64_t advance(std::uint64_t steps, std::uint64_t measure_every,
                        const std::function<bool(const StepSample&)>* done);
  struct alignas(64) FireSums {  // one reduction block of particles in a FIRE iteration
    double power = 0, vv = 0, ff = 0;
  };

  template <bool kCommit, bool kMeasure>
  void pair_loop(double strain_rate, double offset) {  // inside a parallel region
    pair_loop<kCommit, kMeasure>(law_, settings_.dt, strain_rate, offset);
  }
  // kStatic: the minimiser's law at rest (ContactLaw.h, evaluate_static), slides v_t dt.
  template <bool kCommit, bool kMeasure, bool kStatic = false>
  void pair_loop(const ContactLaw& law, double dt, double strain_rate, double offset);
  void fire_gather();                                  // FIRE, inside a parallel region
  void fire_move(const FireMix& mix, double offset);   // FIRE, inside a parallel region
  void particle_pass(const LeapfrogStep& lf);  // inside a parallel region
  // Net force and sum of F_t of particles [begin, end) from the pair loop's forces, into
  // f*[i - begin] (sum_pair_forces, PairForces.h).
  void sum_forces(std::size_t begin, std::size_t end, double* fx, double* fy, double* ft) const;
  StepSample collect(bool measure, double t, double strain, double rate, double& max_disp) const;
  PairSums reduce_pairs(std::size_t begin, std::size_t end) const;
  void add_pair_sums(StepSample& m) const;

  Particles p_;
  Box box_;
  ContactLaw law_;
  ShearProtocol shear_;
  IntegratorSettings settings_;
  NeighbourList list_;
  int threads_ = 1;

  double t0_ = 0.0;
  std::uint64_t steps_ = 0;
  bool dirty_ = false;
  double max_disp_ = 0.0;

  // Derived per particle.
  std::vector<double> inv_mass_, inv_inertia_, radius_, vx_, vy_, radius_spin_;
  // Pair loop output: each pair's force on its owner (PairForces.h) and measurement scratch.
  std::vector<double> pair_fx_, pair_fy_, pair_ft_;
  std::vector<double> m_dx_, m_dy_, m_xi_, m_vn_, m_vt_, m_delta_old_;
  std::vector<std::uint8_t> m_state_;
  std::vector<PairSums> pair_sums_;
  std::vector<ParticleSums> particle_sums_;
  // FIRE: the total force of each particle, (F_x, F_y, T / r), and the block sums of P, |v|^2,
  // |F|^2.
  std::vector<double> fire_fx_, fire_fy_, fire_fr_;
  std::vector<FireSums> fire_sums_;
  StepSample sample_;
};

}  // namespace fj::dem
