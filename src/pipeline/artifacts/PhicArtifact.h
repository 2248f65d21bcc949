#pragma once
// The find_phic artifact (stage `find_phic`, SPEC §4): the jamming point of one (mu, sample), its
// one writer and its one reader (docs/store.md, "Layouts").
//
//   fit/scalars   fit scalars, in this order: phi_c (error: the save grid's step at phi_c /
//                 sqrt 12, a uniform distribution over the step below it), Z0, Z0_raw, pressure (of the state at
//                 phi_c, from the compress index), mu, gamma0 (0 with the static method),
//                 errors 0 (exact); index, found, at_grid_start, step_confirmed, grid_size, shears, and
//                 static = 1 with the static method only, errors NaN; attribute message (the
//                 scan's)
//   trials        table, every phi tried in the order tried: index, phi, G, G_loss (NaN with the
//                 static method), phase, z, z_raw; attribute phase_codes (the codes used)
//   inputs        [compress] (dynamic) or [compress, linear] (static)
// G_th is the recorded param find_phic.G_th (layout 1 also stored it in fit/scalars: read still).
// Units: Z0, mu, gamma0, phi 1; pressure, G, G_loss k_n.

#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/artifacts/Layout.h"
#include "store/Artifact.h"
#include "store/Content.h"

namespace fj::pipeline {

inline constexpr Layout kPhicLayout{"find_phic", 2, 1};

// How a phi was tried: coarse scan, fine scan of the bracket, confirmation above it (dynamic);
// every saved state from the linear artifact (static).
enum class PhicPhase { kCoarse = 0, kFine = 1, kConfirm = 2, kStatic = 3 };

struct PhicTrial {
  std::size_t index = 0;  // the state's row in the compress index
  double phi = 0.0, g = 0.0, g_loss = 0.0;
  PhicPhase phase = PhicPhase::kCoarse;
  double z = 0.0, z_raw = 0.0;
};

struct PhicResult {
  double phi_c_error = 0.0;  // the save grid's step at phi_c / sqrt 12
  double phi_c = 0.0, z0 = 0.0, z0_raw = 0.0, pressure = 0.0, mu = 0.0, gamma0 = 0.0, g_th = 0.0;
  std::size_t index = 0, grid_size = 0, shears = 0;
  bool found = false, at_grid_start = false, step_confirmed = false;
  bool by_static = false;
  std::string message;
  std::vector<PhicTrial> trials;
};

void put_phic(store::Content& content, const PhicResult& result);

// What the fits, figures and report need: phi_c and Z0 of one sample.
struct PhicInput {
  std::string key;
  std::string sample;  // the compress key
  std::filesystem::path file;
  double mu = 0.0, phi_c = 0.0, z0 = 0.0, z0_raw = 0.0;
  double phi_c_error = 0.0;  // the save grid's step at phi_c / sqrt 12
  // How phi_c was found, from the recorded params: find_phic.method ("dynamic" when not
  // recorded) and find_phic.gamma0 (NaN when not recorded).
  std::string method = "dynamic";
  double method_gamma0 = 0.0;
  double g_th = 0.0;  // find_phic.G_th: phi_c is the first saved phi with G > G_th (NaN: not recorded)
};

// InputError when `a` is not a find_phic artifact with its compress artifact as first input.
PhicInput phic_input(const store::Artifact& a);
// Everything put_phic wrote.
PhicResult phic_result(const store::Artifact& a);

}  // namespace fj::pipeline
