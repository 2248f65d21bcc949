#pragma once
// dem::SystemState <-> artifact Content, in an H5MD-like layout (docs/store.md, "Layout"):
//
//   h5md                       attributes version = [1, 1]; groups author, creator (name, version)
//   <prefix>particles/all/position   (N, 2) f64   x, y
//   <prefix>particles/all/momentum   (N, 2) f64   peculiar momenta px, py
//   <prefix>particles/all/{spin, diameter, mass, inertia}   (N) f64
//   <prefix>particles/all/box        attributes dimension = 2, boundary = [periodic, periodic]
//   <prefix>particles/all/box/edges  (2, 2) f64   box vectors [[L, 0], [strain L, L]]
//   <prefix>particles/all/box/{length, strain, offset}   scalars; offset = strain L (unreduced)
//   <prefix>connectivity/contacts/{i, j} (M) u32, delta (M) f64
//   <prefix>clock/{dt, time_origin} f64, step u64, time f64 (derived, for readers)
//   <prefix>observables/phi          scalar f64 (derived, for readers)
// Every dataset of a number with a unit carries it (attribute `unit`, H5MD's name; SPEC §1):
// position, diameter, box lengths, delta in d0; momentum in m0 d0/tau; spin (an angular
// velocity) in 1/tau; mass m0; inertia m0 d0^2; times tau; strain and phi 1.
//
// Adding a field to the state: one line in put_state (and its unit), one in get_state.

#include <string>

#include "dem/SystemState.h"
#include "store/Content.h"

namespace fj::store {

// `prefix` ("" or e.g. "states/phi_0.84/") lets one artifact hold several states.
void put_state(Content& content, const dem::SystemState& state, const std::string& prefix = "");
dem::SystemState get_state(const Content& content, const std::string& prefix = "");

// The H5MD header group; put_state adds it, other writers may too.
void put_h5md_header(Content& content);

}  // namespace fj::store
