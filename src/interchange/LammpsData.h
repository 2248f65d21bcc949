#pragma once
// A state as a LAMMPS data file (2D, atom_style sphere) and back, so that a packing can be
// continued in LAMMPS or brought in from it.
//
// Conventions, checked against Debian's LAMMPS (29 Sep 2021) by tests/interchange/
// test_lammps_real.cpp whenever lmp is installed (a file LAMMPS writes reads back; LAMMPS reads
// ours with our pair energy and pressure):
// - the box is [-L/2, L/2) in x and y, z in [-0.5, 0.5], and the Lees-Edwards offset is the
//   xy tilt (reduced to [-L/2, L/2), as LAMMPS requires);
// - LAMMPS' read_data takes the density column as mass per 3D sphere volume even in 2D, so the
//   file carries density = m / (pi d^3 / 6), which gives back the masses m = d^2 of SPEC §1;
// - type 1 is the large disk, type 2 the small one;
// - velocities are written as p/m, the peculiar velocities: LAMMPS' lab-frame velocities under
//   fix deform remap v are the same whenever the strain rate is zero (every compressed state,
//   and the ends of whole shear cycles);
// - numbers are printed with 17 significant digits, so the round trip is exact;
// - the tangential history of contacts has no place in a data file and is not carried.

#include <iosfwd>

#include "dem/SystemState.h"

namespace fj::interchange {

void write_lammps_data(const dem::SystemState& s, std::ostream& out);

// Reads what write_lammps_data writes, and data files that LAMMPS' write_data produced for such
// a system (atoms in the tilted cell, image flags, any order of ids). Throws
// std::runtime_error with the line number on malformed input.
dem::SystemState read_lammps_data(std::istream& in);

}  // namespace fj::interchange
