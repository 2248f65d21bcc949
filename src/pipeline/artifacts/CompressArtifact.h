#pragma once
// The compress artifact (stage `compress`, SPEC §4): the relaxed state at every phi of the save
// grid of one (mu, sample), its one writer and its one reader (docs/store.md, "Layouts").
//
//   states/<k>/...  the k-th saved state, k = 0, 1, ... in the order saved (ascending phi), in
//                   the layout of store/StateIO.h under the prefix "states/<k>/"
//   states/index    table, one row per saved state, row k for states/<k>/:
//                   phi, z (rattlers removed), z_raw (every contact), pressure (with the
//                   kinetic and dashpot parts), and its rest test (docs/rest.md): rest_class
//                   (0 moving, 1 balanced, 2 unjammed), force_ratio (largest static force on a
//                   network disk / mean contact force), T, static_pressure (springs only),
//                   pressure_change (|dP|/P over the last verification window, NaN: none),
//                   relax_time (tau relaxed at this phi), windows (verification windows)
//   inputs          [generate]; mu and the contact law are the recorded params compress.mu and
//                   model.* (in the key, not in the data)

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "dem/ContactLaw.h"
#include "dem/SystemState.h"
#include "params/Params.h"
#include "pipeline/artifacts/Layout.h"
#include "store/Artifact.h"
#include "store/Content.h"

namespace fj::pipeline {

struct CompressRow {
  double phi = 0.0, z = 0.0, z_raw = 0.0, pressure = 0.0;
  // The rest test of the saved state; NaN in artifacts written before it was recorded.
  double rest_class = std::nan(""), force_ratio = std::nan(""), temperature = std::nan("");
  double static_pressure = std::nan(""), pressure_change = std::nan(""), relax_time = std::nan("");
  double windows = std::nan("");
};

inline constexpr Layout kCompressLayout{"compress", 1};

// The group of the index table (the checkpoint's layout names it too).
inline constexpr const char* kCompressIndex = "states/index";

// The prefix of the k-th saved state ("states/<k>/").
std::string compress_state_prefix(std::size_t k);

// The writer: each saved state as it comes, then the index of all of them.
void put_compress_state(store::Content& content, std::size_t k, const dem::SystemState& state);
void put_compress_index(store::Content& content, const std::vector<CompressRow>& rows);
// The index as put_compress_index wrote it (also the reader of a checkpoint's partial index).
std::vector<CompressRow> get_compress_index(const store::Content& content);

struct CompressInput {
  std::string key, generate;  // generate: the input key
  std::filesystem::path file;
  double mu = 0.0;
  double t_relax_min = 0.0;        // relax.t_relax_min as recorded, NaN when it is not
  double delta_phi = 0.0;          // compress.delta_phi as recorded, NaN when it is not
  std::string relax_rule = "cold";  // relax.rule as recorded (cold when it is not: before it)
  std::string relax_method = "dynamics";  // relax.method as recorded (dynamics: before it)
  double force_tol = 0.0, p_floor = 0.0;  // relax.force_tol, relax.P_floor; NaN under cold
  std::vector<CompressRow> index;  // row k describes states/<k>/

  std::vector<double> phis() const;
  // The rule of the relaxation in a few words: "cold", "rest 0.001/1e-08" (force_tol/P_floor), or
  // under relax.method = fire "fire 0.001/1e-08".
  std::string rule_label() const;
  // The row of the saved state nearest phi (the first of equals); index must not be empty.
  std::size_t nearest(double phi) const;
};

// InputError naming the file when `a` is not a compress artifact (or does not record
// compress.mu).
CompressInput compress_input(const store::Artifact& a);
// The k-th saved state.
dem::SystemState compress_state(const store::Artifact& a, std::size_t k);
// The contact law the compression ran with: its recorded model.* and compress.mu. InputError
// when they are not recorded.
dem::ContactLaw contact_law_of(const store::Artifact& compress);
// The law of a compress input, for a stage that shears or solves its states: the compression's
// own. The params' model.* must say the same (a --set model.kn=2 on such an input would ask for
// a law the history was not made with): otherwise InputError naming the key and both values.
dem::ContactLaw law_of_compress_input(const store::Artifact& compress, const params::Params& p);

}  // namespace fj::pipeline
