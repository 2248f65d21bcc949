#pragma once
// The shear artifact (stage `shear`, SPEC §4): one oscillatory shear of one saved state, its one
// writer and its one reader (docs/store.md, "Layouts").
//
//   observables/shear   table, one row per stress sample:
//                       time, strain, shear_stress, pressure, sliding_fraction
//   observables/cycles  table, one row per complete cycle: cycle, G, G_loss, Z, Z_raw
//                       (Z, Z_raw at the cycle's end; NaN past the cycles the run recorded)
//   observables/loop    table, the last cycle's stress-strain loop: strain, stress_change
//                       (sigma - sigma at the cycle's start)
//   results/moduli      fit scalars G, G_loss (of the last cycle), mu, phi (the saved state's),
//                       gamma0, in this order, errors 0
//   final/...           the state at the end of the run (store/StateIO.h, prefix "final/")
//   inputs              [compress] (a shear at --phi) or [compress, find_phic] (at phi_c + --dphi);
//                       omega is the recorded param shear.omega

#include <filesystem>
#include <string>
#include <vector>

#include "analysis/Moduli.h"
#include "protocol/ShearRun.h"
#include "pipeline/artifacts/Layout.h"
#include "store/Artifact.h"
#include "store/Content.h"

namespace fj::pipeline {

inline constexpr Layout kShearLayout{"shear", 1};

// The prefix of the final state ("final/").
std::string shear_final_prefix();

struct ShearModuli {
  double g = 0.0, g_loss = 0.0, mu = 0.0, phi = 0.0, gamma0 = 0.0;
};

// The writer: the record's time series, G and G'' per cycle and the last cycle's loop, the
// moduli of the last cycle, and the final state. std::runtime_error when no cycle is complete.
void put_shear(store::Content& content, const protocol::ShearRecord& record,
               const std::vector<analysis::CycleModuli>& cycles,
               const analysis::StressStrainLoop& loop, double mu, double phi, double gamma0);
// results/moduli alone (put_shear writes it; tests make synthetic shears with it).
void put_shear_moduli(store::Content& content, const ShearModuli& moduli);

// What the readers need of a shear artifact, without its time series.
struct ShearInput {
  std::string key;
  std::string sample;  // the compress key
  std::filesystem::path file;
  double mu = 0.0, phi = 0.0, gamma0 = 0.0, g = 0.0, g_loss = 0.0;
  double omega = 0.0;  // NaN when not recorded
};

// InputError when `a` is not a shear artifact with its compress artifact as first input.
ShearInput shear_input(const store::Artifact& a);

struct ShearLoop {
  std::vector<double> strain, stress_change;
};
ShearLoop shear_loop(const store::Artifact& a);
// G of every complete cycle, in order (the last is ShearInput::g).
std::vector<double> shear_cycle_g(const store::Artifact& a);
// The same, or empty when the artifact holds no cycles (a synthetic shear of put_shear_moduli
// alone): the figures' table builders then take its convergence as not known.
std::vector<double> shear_cycle_g_or_none(const store::Artifact& a);

}  // namespace fj::pipeline
