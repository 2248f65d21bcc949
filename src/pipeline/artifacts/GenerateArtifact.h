#pragma once
// The generate artifact (stage `generate`, SPEC §4): one relaxed random packing, its one writer
// and its one reader (docs/store.md, "Layouts").
//
//   (root)       the state, in the layout of store/StateIO.h without a prefix: particles/all/*,
//                connectivity/contacts/*, clock/*, observables/phi, the h5md header
//   inputs       none; N, phi_I, the seed and the law (model.kn, model.eta_n) are recorded params
// The convert artifact (`convert from-lammps`) has the same layout under its own kind: one state
// at the root, its key the data file's SHA-256.

#include <optional>

#include "dem/SystemState.h"
#include "pipeline/artifacts/Layout.h"
#include "store/Artifact.h"
#include "store/Content.h"

namespace fj::pipeline {

inline constexpr Layout kGenerateLayout{"generate", 1};
inline constexpr Layout kConvertLayout{"convert", 1};

void put_generated(store::Content& content, const dem::SystemState& state);
void put_converted(store::Content& content, const dem::SystemState& state);

// The state of a generate artifact; InputError naming the file when `a` is of another stage.
dem::SystemState generated_state(const store::Artifact& a);
// N as recorded (generate.N), nullopt when not recorded.
std::optional<double> generated_n(const store::Artifact& a);

}  // namespace fj::pipeline
