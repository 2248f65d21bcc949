// LAMMPS data files: the round trip keeps positions, diameters, masses and the box exactly.

#include <gtest/gtest.h>

#include <sstream>

#include "dem/RandomPlacement.h"
#include "dem/Relaxation.h"
#include "interchange/LammpsData.h"

namespace fj::interchange {
namespace {

dem::SystemState sheared_state() {
  dem::Simulation sim(dem::random_placement(100, 0.85, 3), dem::ContactLaw{},
                      dem::ShearProtocol{0.2, 0.05}, {0.05, 0.3, 1});
  sim.run(500);
  return sim.state();
}

TEST(LammpsData, RoundTripKeepsPositionsBoxAndSpecies) {
  const dem::SystemState s = sheared_state();
  std::stringstream file;
  write_lammps_data(s, file);
  const dem::SystemState r = read_lammps_data(file);
  ASSERT_EQ(r.particles.size(), s.particles.size());
  EXPECT_EQ(r.box.L, s.box.L);
  EXPECT_NEAR(r.box.reduced_offset(), s.box.reduced_offset(), 1e-14);
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    EXPECT_EQ(r.particles.x[i], s.particles.x[i]);
    EXPECT_EQ(r.particles.y[i], s.particles.y[i]);
    EXPECT_EQ(r.particles.diameter[i], s.particles.diameter[i]);
    EXPECT_EQ(r.particles.mass[i], s.particles.mass[i]);
    EXPECT_EQ(r.particles.inertia[i], s.particles.inertia[i]);
    EXPECT_NEAR(r.particles.px[i], s.particles.px[i], 1e-15 * (1 + std::fabs(s.particles.px[i])));
    EXPECT_EQ(r.particles.spin[i], s.particles.spin[i]);
  }
}

TEST(LammpsData, DensityColumnFollowsLammpsThreeDimensionalConvention) {
  dem::SystemState s;
  s.particles.add(0.1, 0.2, 1.0);
  s.box.L = 10.0;
  std::stringstream file;
  write_lammps_data(s, file);
  const std::string text = file.str();
  // m = 1 for d = 1: density = 1 / (pi / 6) = 6 / pi.
  EXPECT_NE(text.find(" 1.9098593171027443 "), std::string::npos) << text;
  EXPECT_NE(text.find("0 0 xy xz yz"), std::string::npos);
}

TEST(LammpsData, ReadsAtomsInTheTiltedCellAndAnyIdOrder) {
  std::stringstream file(
      "written by LAMMPS\n\n2 atoms\n2 atom types\n\n0 10 xlo xhi\n0 10 ylo yhi\n"
      "-0.5 0.5 zlo zhi\n3 0 0 xy xz yz\n\nAtoms # sphere\n\n"
      "2 2 0.7142857142857143 5.3476 11.0 9.5 0 0 0 0\n1 1 1 1.9098593171027443 5 5 0 0 0 0\n");
  const dem::SystemState s = read_lammps_data(file);
  ASSERT_EQ(s.particles.size(), 2u);
  EXPECT_EQ(s.particles.diameter[0], 1.0);  // id 1 first
  EXPECT_EQ(s.particles.mass[0], 1.0);
  EXPECT_NEAR(s.particles.x[0], 0.0, 1e-15);  // centred box
  EXPECT_NEAR(s.particles.x[1], -4.0, 1e-12);  // 11 - 5 = 6, its x image 6 - 10
}

TEST(LammpsData, MalformedInputNamesTheLine) {
  std::stringstream file("t\n\n1 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n\nAtoms\n\n1 1 abc 1 0 0 0\n");
  try {
    read_lammps_data(file);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("line 9"), std::string::npos) << e.what();
  }
}

// Every field is read whole (params/Number.h): "1.5" is no atom id and "0.5x" no coordinate,
// where std::stol and std::stod took their leading digits.
TEST(LammpsData, FieldsAreReadWholeAndFailuresNameLineAndColumn) {
  const std::string head = "t\n\n1 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n\nAtoms\n\n";
  for (const auto& [atom, what] :
       {std::pair<std::string, std::string>{"1.5 1 1 1 0 0 0\n", "expected an atom id in column 1"},
        {"1 1 1 1 0.5x 0 0\n", "expected a number in column 5"}}) {
    std::stringstream file(head + atom);
    try {
      read_lammps_data(file);
      FAIL() << atom;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("line 9: " + what), std::string::npos) << e.what();
    }
  }
}

// Faults convert used to pass on (issue 24): each refused at its own line, saying what is wrong.
TEST(LammpsData, ImpossibleFilesAreRefusedAtTheLineThatIsWrong) {
  const auto file = [](const std::string& n, const std::string& tilt, const std::string& atoms,
                       const std::string& velocities = "") {
    return "t\n\n" + n + " atoms\n0 4 xlo xhi\n0 4 ylo yhi\n" + tilt + " 0 0 xy xz yz\n\nAtoms\n\n" +
           atoms + (velocities.empty() ? "" : "\nVelocities\n\n" + velocities);
  };
  const std::string a1 = "1 1 1 1.9 1 1 0\n", a2 = "2 1 1 1.9 3 1 0\n";
  struct Case {
    std::string text, why;
  };
  const std::vector<Case> cases = {
      {file("-5", "0", a1 + a2), "line 3: the header says -5 atoms; a packing has at least one"},
      {file("2", "1e300", a1 + a2), "line 6: the tilt xy = 1.0000000000000001e+300 is outside [-L/2, L/2]"},
      {file("2", "0", a1 + "2 1 1 1.9 3 1 0.5\n"), "line 11: atom 2 has z = 0.5; a 2D packing lies in z = 0"},
      {file("2", "0", a1 + "2 1 1 1.9 1 1 0\n"), "line 11: atoms 1 and 2 are at the same position"},
      {file("2", "0", a1 + "2 1 1 1.9 5 1 0\n"), "line 11: atoms 1 and 2 are at the same position"},
      {file("2", "0", a1 + "1 1 1 1.9 3 1 0\n"), "line 11: atom 1 is given twice in Atoms (first at line 10)"},
      {file("2", "0", a1 + "2 1 -1 1.9 3 1 0\n"), "line 11: atom 2 has diameter -1; it must be > 0"},
      {file("2", "0", a1 + "2 1 1 0 3 1 0\n"), "line 11: atom 2 has density 0; it must be > 0"},
      {file("2", "0", a1 + a2, "1 0 0 0 0 0 0\n3 0 0 0 0 0 0\n"),
       "line 16: atom 3 has a Velocities line but no Atoms line"},
  };
  for (const Case& c : cases) {
    std::stringstream in(c.text);
    try {
      read_lammps_data(in);
      ADD_FAILURE() << "accepted:\n" << c.text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(c.why), std::string::npos) << e.what();
    }
  }
  std::stringstream fine(file("2", "-2", a1 + a2));  // a tilt of exactly -L/2 is LAMMPS' own
  EXPECT_EQ(read_lammps_data(fine).particles.size(), 2u);
}

}  // namespace
}  // namespace fj::interchange
