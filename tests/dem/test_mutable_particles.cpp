// Simulation::mutable_particles(): a driver may move disks anywhere between steps; the next
// force computation, measurement or step must see every contact the new positions make, however
// far the disks moved (the neighbour list is rebuilt after an edit).

#include <gtest/gtest.h>

#include <vector>

#include "dem/Simulation.h"

namespace fj::dem {
namespace {

constexpr double kXi = 0.01;  // the overlap the disks are moved into

// Two large disks 10 apart: far beyond the skin, so the list holds no pair.
SystemState far_apart() {
  SystemState s;
  s.particles.add(-5.0, 0.0, 1.0);
  s.particles.add(5.0, 0.0, 1.0);
  s.box.L = 20.0;
  return s;
}

Simulation simulation() {
  Simulation sim(far_apart(), ContactLaw{}, ShearProtocol{}, {0.05, 0.3, 1});
  EXPECT_EQ(sim.neighbours().pair_count(), 0u);
  return sim;
}

void into_contact(Simulation& sim) {
  Particles& p = sim.mutable_particles();
  p.x[0] = -0.5 * (1.0 - kXi);
  p.x[1] = 0.5 * (1.0 - kXi);
}

TEST(MutableParticles, ForcesSeeAContactMadeFromFarApart) {
  Simulation sim = simulation();
  into_contact(sim);
  std::vector<double> fx, fy, torque;
  sim.compute_forces(fx, fy, torque);
  const double xi = 1.0 - (sim.particles().x[1] - sim.particles().x[0]);
  EXPECT_EQ(fx[0], -sim.law().kn * xi) << "disk 0 is pushed to -x by the spring alone (at rest)";
  EXPECT_EQ(fx[1], -fx[0]);
}

TEST(MutableParticles, MeasureSeesAContactMadeFromFarApart) {
  Simulation sim = simulation();
  into_contact(sim);
  const StepSample m = sim.measure();
  EXPECT_EQ(m.contacts, 1u);
  EXPECT_GT(m.elastic_normal, 0.0);
}

TEST(MutableParticles, StepSeesAContactMadeFromFarApartAndTheDisksRepel) {
  Simulation sim = simulation();
  into_contact(sim);
  sim.step(true);
  EXPECT_EQ(sim.sample().contacts, 1u);
  EXPECT_LT(sim.particles().px[0], 0.0);
  EXPECT_GT(sim.particles().px[1], 0.0);
  // And back apart: the contact (and its pair) is gone at the next measurement.
  Particles& p = sim.mutable_particles();
  p.x = {-5.0, 5.0};
  EXPECT_EQ(sim.measure().contacts, 0u);
  EXPECT_EQ(sim.neighbours().pair_count(), 0u);
}

}  // namespace
}  // namespace fj::dem
