#pragma once
// Verlet list of pairs built from a cell list, with the tangential history of each pair.
//
// A pair (i, j) is listed once, in the row of its owner, when |r_ij| < (d_i + d_j)/2 + skin at
// build time. The owner is the smaller index when i + j is even and the larger one when it is
// odd, so that every particle owns about half of its pairs and rows are balanced whatever the
// numbering (with "owner = smaller index", the first particles would own almost all pairs and
// the first thread would do most of the work). The list
// stays valid while no unlisted pair can have reached contact: every pair's separation has
// changed by at most 2 max_i |r_i - r_i(build)| + |Lees-Edwards offset drift|, so the list is
// rebuilt once that bound reaches the skin.
//
// Layout: the pairs owned by i are k in [row_start[i], row_start[i+1]), sorted by partner j.
// Forces are summed per particle in a fixed order: the pair loop writes each pair's force on its
// owner once (pair k's F), and the particle pass sums, for particle i, +F of its owned pairs in
// row order, then -F of the pairs it is the partner of, in the order of k (`partnered`). The
// order is fixed by the positions alone, so the sums do not depend on the thread count.
//
// The tangential history delta[k] belongs to the pair, not to the list: a rebuild carries it
// over to the new list for every pair listed in both.

#include <cstddef>
#include <cmath>
#include <cstdint>
#include <vector>

#include "dem/Box.h"
#include "dem/Particles.h"

namespace fj::dem {

class NeighbourList {
 public:
  explicit NeighbourList(double skin = 0.3);

  void build(const Particles& p, const Box& box);

  // True when the list may miss a contact: 2 max_disp + |offset drift| >= skin (or L changed).
  bool stale(double max_displacement, const Box& box) const;
  // The same rule against a given reference offset (strain * L at the last build).
  bool stale(double max_displacement, double offset, double reference_offset) const {
    return 2.0 * max_displacement + std::fabs(offset - reference_offset) >= skin_;
  }

  double skin() const { return skin_; }
  std::size_t pair_count() const { return partner.size(); }
  std::uint64_t builds() const { return builds_; }

  // The particle whose row holds pair (i, j).
  static std::size_t owner(std::size_t i, std::size_t j) {
    return ((i + j) % 2 == 0) == (i < j) ? i : j;
  }

  // Index of pair (i, j) (either order), or -1 when it is not listed.
  std::ptrdiff_t find(std::size_t i, std::size_t j) const;

  // Heap bytes held by the list and its history.
  std::size_t bytes() const;

  // Pairs: owner and partner of pair k; the pairs of owner i are k in [row_start[i], row_start[i+1]).
  std::vector<std::uint32_t> owner_of, partner, row_start;
  std::vector<double> delta;  // tangential spring of each pair; 0 when not in contact
  std::vector<double> reach;  // contact distance (d_i + d_j)/2 of each pair
  // The pairs particle j is the partner of, ascending in k: partnered[q] for q in
  // [partnered_start[j], partnered_start[j+1]).
  std::vector<std::uint32_t> partnered, partnered_start;
  // Positions and Lees-Edwards offset (strain * L, not reduced) at the last build.
  std::vector<double> x_ref, y_ref;
  double offset_ref = 0.0;
  double L_ref = 0.0;

 private:
  void collect_brute_force(const Particles& p, const Box& box);
  void collect_with_cells(const Particles& p, const Box& box, std::size_t cells);
  void append_row(std::vector<std::uint32_t>& row);
  void carry_history(const std::vector<std::uint32_t>& old_start,
                     const std::vector<std::uint32_t>& old_partner,
                     const std::vector<double>& old_delta);
  void index_partners(std::size_t n);

  double skin_;
  std::uint64_t builds_ = 0;
};

// Every pair (i, j), i < j, with minimum-image |r_ij| < (d_i + d_j)/2 + skin, by an O(N^2) search:
// the reference that the cell-list build is tested against.
std::vector<std::pair<std::uint32_t, std::uint32_t>> brute_force_pairs(const Particles& p,
                                                                         const Box& box,
                                                                         double skin);

}  // namespace fj::dem
