#pragma once
// Does a saved state stay what it is? (docs/rest.md, "Checking a compression")
// The state is relaxed `time` more under its own law, by the damped dynamics (or by the method
// `relax` names: dem::relax_for, docs/rest.md), and its class
// (rigid, unjammed, flowing: the static response of SPEC §7), G_static, static pressure and
// force ratio are compared before and after. A state at rest keeps its class and its G_static.
// The all-stuck G, the contacts at the Coulomb limit and what moved (below) are reported beside
// it: near phi_c(mu = 1) G_static changes by a few percent with P unchanged, and the all-stuck G
// with it, as network contacts of next to no force are made or broken (docs/rest.md, "What
// moves G_static at mu = 1").

#include "dem/ContactLaw.h"
#include "dem/Relaxation.h"
#include "dem/Rest.h"
#include "dem/Simulation.h"
#include "dem/SystemState.h"
#include "linear/StaticResponse.h"

namespace fj::protocol {

struct RestCheckSide {
  linear::ResponseStatus status = linear::ResponseStatus::kUnjammed;
  double g = 0.0;        // G_static, sliding contacts as sliding
  double g_stuck = 0.0;  // G_static with every contact stuck: no contact at the Coulomb limit
                         // can flip it, so it moves only when the disks do
  std::size_t sliding = 0;  // contacts at the Coulomb limit, |k_t delta| >= mu k_n xi
  dem::RestMeasure rest;
  double z = 0.0;  // rattlers removed
};

struct RestCheck {
  RestCheckSide before, after;
  // What moved: the largest distance a disk of the network (rattlers of the state before
  // removed) moved over the window, in d0; and the network contacts made and broken (pairs of
  // network disks in contact after and not before, and the reverse), with the largest overlap
  // any of them has where it exists, over the network's mean overlap there. A contact made or
  // broken at a vanishing overlap carries no force (P and the force ratio do not see it) but a
  // whole spring k_n, which G_static does see.
  double max_displacement = 0.0;
  std::size_t contacts_made = 0, contacts_broken = 0;
  double changed_overlap = 0.0;
  // Same class and |G_after - G_before| <= rtol |G_before| (G = 0 on both sides when unjammed).
  bool kept(double rtol) const;
  double g_change() const;  // (G_after - G_before) / |G_before|; 0 when both are 0
  double g_stuck_change() const;  // the same of the all-stuck G
};

RestCheck check_rest(const dem::SystemState& state, const dem::ContactLaw& law,
                     const dem::IntegratorSettings& integrator, double time,
                     const linear::StaticOptions& solve = {},
                     const dem::RelaxSettings& relax = {});

}  // namespace fj::protocol
