// The LAMMPS interchange against real LAMMPS (Debian's lammps, the one bench/ compares with):
// a data file LAMMPS writes reads back with its N, box, tilt, diameters, masses, positions and
// velocities; and LAMMPS, reading the data file we write, reports on `run 0` the pair energy and
// pressure our Observables give for the same state. Skipped, with the reason, when no LAMMPS
// executable is on the PATH (`apt-get install lammps`; scripts/setup-debian.sh installs it).
//
// Tolerances. The data files carry 17 significant digits both ways, so both codes see the same
// doubles; what remains is the order of floating-point sums and, for the energy, the cubic
// spline of LAMMPS' pair_style table: measured at 1e-15 relative (the pressures agreed to the
// last digit, the energy to 9e-16). 1e-9 leaves six orders of margin for other LAMMPS builds
// and compilers, and still catches any convention error (a factor 2 in the energy, the 3D density
// column, the area, the tilt), each of which is O(1).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "common/Lammps.h"
#include "dem/Observables.h"
#include "dem/RandomPlacement.h"
#include "dem/Relaxation.h"
#include "dem/Simulation.h"
#include "interchange/LammpsData.h"

namespace fj::interchange {
namespace {

namespace fs = std::filesystem;
using test_support::run_lammps;
using test_support::TempDir;

constexpr double kRelTol = 1e-9;

// The numbers of the thermo line after the header line that starts with "Step", for the
// `k`-th run of the log (k = 0, 1, ...).
std::vector<double> thermo_row(const std::string& log, int k) {
  std::istringstream in(log);
  std::string line;
  int seen = -1;
  while (std::getline(in, line)) {
    if (line.rfind("   Step ", 0) == 0 || line.rfind("Step ", 0) == 0) {
      if (++seen < k) continue;
      std::getline(in, line);
      std::istringstream row(line);
      std::vector<double> v;
      for (double x; row >> x;) v.push_back(x);
      return v;
    }
  }
  ADD_FAILURE() << "no thermo output " << k << " in\n" << log;
  return {};
}

void expect_relative(double ours, double lammps, const char* what) {
  EXPECT_LE(std::fabs(ours - lammps), kRelTol * std::fabs(ours))
      << what << ": ours " << ours << ", LAMMPS " << lammps << ", relative difference "
      << std::fabs(ours - lammps) / std::fabs(ours);
}

TEST(LammpsReal, DataFileWrittenByLammpsReadsBackWithItsAtomsAndBox) {
  FJ_REQUIRE_LAMMPS(lmp);
  TempDir dir;
  // A tilted 2D box, bidisperse disks at random, masses d^2 (density/disc 4/pi), random
  // velocities and spins; write_data as the benchmark's preparation does, and a dump with
  // every per-atom value to 17 digits to compare with.
  const double L = 12.5, tilt = 1.5, small = 1.0 / 1.4;
  const int n_large = 40, n_small = 40;
  char script[2048];
  std::snprintf(script, sizeof script,
                "units lj\ndimension 2\natom_style sphere\nboundary p p p\natom_modify map array\n"
                "region box prism 0 %.17g 0 %.17g -0.5 0.5 %.17g 0 0\ncreate_box 2 box\n"
                "create_atoms 1 random %d 4321 NULL\ncreate_atoms 2 random %d 4328 NULL\n"
                "set type 1 diameter 1.0\nset type 2 diameter %.17g\n"
                "set group all density/disc %.17g\n"
                "velocity all create 1.0 87 dist gaussian\nset group all omega 0 0 0.25\n"
                "comm_modify vel yes\npair_style granular\n"
                "pair_coeff * * hooke 1.0 1.0 tangential linear_history 1.0 1.0 0.01 damping velocity\n"
                "write_data pack.data\n"
                "write_dump all custom atoms.dump id diameter mass x y vx vy omegaz modify sort id "
                "format float %%.17g\n",
                L, L, tilt, n_large, n_small, small, 4.0 / M_PI);
  run_lammps(*lmp, dir.path(), script);

  std::ifstream data(dir / "pack.data");
  ASSERT_TRUE(data) << "LAMMPS wrote no data file";
  const dem::SystemState s = read_lammps_data(data);
  ASSERT_EQ(s.particles.size(), static_cast<std::size_t>(n_large + n_small));
  EXPECT_EQ(s.box.L, L);
  EXPECT_NEAR(s.box.strain, tilt / L, 1e-15);

  // The dump: 9 header lines, then one atom a line in id order.
  std::ifstream dump(dir / "atoms.dump");
  std::string line;
  for (int k = 0; k < 9; ++k) std::getline(dump, line);
  const dem::Particles& p = s.particles;
  int large = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    long id;
    double d, m, x, y, vx, vy, wz;
    ASSERT_TRUE(dump >> id >> d >> m >> x >> y >> vx >> vy >> wz) << "dump row " << i;
    ASSERT_EQ(id, static_cast<long>(i + 1));
    EXPECT_EQ(p.diameter[i], d) << "atom " << id;
    large += d == 1.0;
    EXPECT_NEAR(p.mass[i], m, 1e-14 * m) << "atom " << id;
    EXPECT_NEAR(p.mass[i], d * d, 1e-14) << "atom " << id << ": m = d^2 (SPEC §1)";
    // Same place up to the Lees-Edwards images: LAMMPS' box is [0, L) with the tilted cell,
    // ours centred.
    double dx = p.x[i] - (x - 0.5 * L), dy = p.y[i] - (y - 0.5 * L);
    s.box.minimum_image(dx, dy);
    EXPECT_NEAR(std::hypot(dx, dy), 0.0, 1e-12) << "atom " << id;
    EXPECT_NEAR(p.px[i] / p.mass[i], vx, 1e-14 * (1 + std::fabs(vx))) << "atom " << id;
    EXPECT_NEAR(p.py[i] / p.mass[i], vy, 1e-14 * (1 + std::fabs(vy))) << "atom " << id;
    EXPECT_EQ(p.spin[i], wz) << "atom " << id;
  }
  EXPECT_EQ(large, n_large);
}

// Our pair energy and pressure of a state with overlaps, a Lees-Edwards offset and velocities,
// and LAMMPS' on `run 0` of the data file we write for it: the benchmark's pair_style granular
// (our law with mu = 0: Hookean spring plus the velocity dashpot) for the full pressure, and a
// tabulated harmonic pair E = kn xi^2 / 2 at rest for the energy and the elastic pressure
// (granular pair styles tally no energy; this LAMMPS has no harmonic/cut).
TEST(LammpsReal, LammpsReadsOurDataFileWithOurPairEnergyAndPressure) {
  FJ_REQUIRE_LAMMPS(lmp);
  TempDir dir;
  dem::SystemState s = dem::random_placement(200, 0.8, 11);
  s.box.strain = 0.13;  // a sheared box: LAMMPS' xy tilt
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1e-2, 1e-2);
  dem::Particles& p = s.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.px[i] = u(rng) * p.mass[i];
    p.py[i] = u(rng) * p.mass[i];
  }
  dem::ContactLaw law;  // kn = eta_n = 1, as the benchmark's pair_coeff
  law.kn = 1.5;
  law.eta_n = 0.7;

  auto observe = [&](const dem::SystemState& state) {
    dem::Simulation sim(state, law);
    const dem::StepSample m = sim.measure();
    EXPECT_EQ(sim.box().reduced_offset(), state.box.reduced_offset());
    return std::pair{m.elastic_normal, dem::stress(m, state.box.L).pressure()};
  };
  const auto [energy_moving, pressure_moving] = observe(s);
  dem::SystemState at_rest = s;
  std::fill(at_rest.particles.px.begin(), at_rest.particles.px.end(), 0.0);
  std::fill(at_rest.particles.py.begin(), at_rest.particles.py.end(), 0.0);
  const auto [energy, pressure] = observe(at_rest);
  ASSERT_GT(energy, 0.0) << "the state must have overlaps";
  ASSERT_GT(std::fabs(pressure_moving - pressure), 1e3 * kRelTol * pressure)
      << "the dashpots and the kinetic part must show well above the tolerance";
  EXPECT_EQ(energy_moving, energy);

  {
    std::ofstream f(dir / "ours.data");
    write_lammps_data(s, f);
  }
  // One table per species pair: E = kn (rc - r)^2 / 2, F = kn (rc - r) for r < rc =
  // (d_i + d_j) / 2, on the points LAMMPS' R keyword gives; FPRIME makes the spline of F exact.
  std::ofstream table(dir / "harmonic.table");
  const double small = dem::kLargeDiameter / dem::kSizeRatio;
  const std::map<std::string, double> pairs = {
      {"LL", 1.0}, {"LS", 0.5 * (1.0 + small)}, {"SS", small}};
  const int points = 2001;
  for (const auto& [name, rc] : pairs) {
    const double rlo = 1e-3 * rc;
    char head[200];
    std::snprintf(head, sizeof head, "%s\nN %d R %.17g %.17g FPRIME %.17g %.17g\n\n", name.c_str(),
                  points, rlo, rc, -law.kn, -law.kn);
    table << head;
    for (int k = 0; k < points; ++k) {
      const double r = rlo + (rc - rlo) * k / (points - 1), xi = rc - r;
      char row[200];
      std::snprintf(row, sizeof row, "%d %.17g %.17g %.17g\n", k + 1, r, 0.5 * law.kn * xi * xi,
                    law.kn * xi);
      table << row;
    }
    table << "\n";
  }
  table.close();
  char script[2048];
  std::snprintf(
      script, sizeof script,
      "units lj\ndimension 2\natom_style sphere\nboundary p p p\natom_modify map array\n"
      "read_data ours.data\ncomm_modify vel yes\n"
      "pair_style granular\npair_coeff * * hooke %.17g %.17g tangential linear_history 1.0 1.0 "
      "0.0 damping velocity\n"
      "thermo_style custom step pe press\nthermo_modify norm no format float %%.17g\nrun 0\n"
      "velocity all set 0 0 0\n"
      "pair_style table spline 100000\npair_coeff 1 1 harmonic.table LL\n"
      "pair_coeff 1 2 harmonic.table LS\npair_coeff 2 2 harmonic.table SS\nrun 0\n",
      law.kn, law.eta_n);
  const std::string log = run_lammps(*lmp, dir.path(), script);
  const std::vector<double> granular = thermo_row(log, 0), harmonic = thermo_row(log, 1);
  ASSERT_EQ(granular.size(), 3u) << log;
  ASSERT_EQ(harmonic.size(), 3u) << log;
  expect_relative(pressure_moving, granular[2], "pressure, pair_style granular with velocities");
  expect_relative(energy, harmonic[1], "pair energy, harmonic table at rest");
  expect_relative(pressure, harmonic[2], "pressure, harmonic table at rest");
}

}  // namespace
}  // namespace fj::interchange
