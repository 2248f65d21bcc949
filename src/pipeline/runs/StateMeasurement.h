#pragma once
// A state's coordination (with and without rattlers) and pressure, measured one way for every
// stage that writes them beside a state: compress for each saved state, linear for a single
// state. The engine finds the state's overlapping pairs first (a LAMMPS data file carries no
// contacts: fresh, stuck, delta = 0; a saved state keeps its own), and the pressure is the
// engine's measured stress at that instant (kinetic part included).

#include "dem/ContactLaw.h"
#include "dem/Simulation.h"
#include "dem/SystemState.h"

namespace fj::pipeline {

struct StateMeasurement {
  dem::SystemState state;  // with the contacts the engine found
  double z = 0.0, z_raw = 0.0, pressure = 0.0;
};

StateMeasurement measure_state(const dem::SystemState& s, const dem::ContactLaw& law,
                               const dem::IntegratorSettings& integrator);

}  // namespace fj::pipeline
