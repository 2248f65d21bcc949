#include "dem/NeighbourList.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fj::dem {

namespace {

double max_diameter(const Particles& p) {
  double d = 0.0;
  for (double di : p.diameter) d = std::max(d, di);
  return d;
}

// True when i and j (minimum image) are closer than their contact distance plus the skin.
bool within(const Particles& p, std::size_t i, std::size_t j, double L, double offset,
            double skin) {
  double dx = p.x[i] - p.x[j];
  double dy = p.y[i] - p.y[j];
  Box::minimum_image(dx, dy, L, offset);
  const double reach = 0.5 * (p.diameter[i] + p.diameter[j]) + skin;
  return dx * dx + dy * dy < reach * reach;
}

}  // namespace

NeighbourList::NeighbourList(double skin) : skin_(skin) {
  if (!(skin > 0.0)) throw std::invalid_argument("neighbour-list skin must be > 0");
}

bool NeighbourList::stale(double max_displacement, const Box& box) const {
  return box.L != L_ref || stale(max_displacement, box.strain * box.L, offset_ref);
}

void NeighbourList::build(const Particles& p, const Box& box) {
  const std::size_t n = p.size();
  std::vector<std::uint32_t> old_start = std::move(row_start);
  std::vector<std::uint32_t> old_partner = std::move(partner);
  std::vector<double> old_delta = std::move(delta);

  row_start.assign(1, 0);
  row_start.reserve(n + 1);
  partner.clear();
  const double cell_reach = max_diameter(p) + skin_;
  const auto cells = static_cast<std::size_t>(std::floor(box.L / cell_reach));
  if (cells >= 3)
    collect_with_cells(p, box, cells);
  else
    collect_brute_force(p, box);

  carry_history(old_start, old_partner, old_delta);
  owner_of.resize(partner.size());
  reach.resize(partner.size());
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k) {
      owner_of[k] = static_cast<std::uint32_t>(i);
      // The same sum as d_i/2 + d_j/2 anywhere else, so contact tests agree bitwise.
      reach[k] = 0.5 * p.diameter[i] + 0.5 * p.diameter[partner[k]];
    }
  index_partners(n);
  x_ref = p.x;
  y_ref = p.y;
  offset_ref = box.strain * box.L;
  L_ref = box.L;
  ++builds_;
}

void NeighbourList::append_row(std::vector<std::uint32_t>& row) {
  std::sort(row.begin(), row.end());
  partner.insert(partner.end(), row.begin(), row.end());
  row_start.push_back(static_cast<std::uint32_t>(partner.size()));
  row.clear();
}

void NeighbourList::collect_brute_force(const Particles& p, const Box& box) {
  const double off = box.reduced_offset();
  std::vector<std::uint32_t> row;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = 0; j < p.size(); ++j)
      if (j != i && owner(i, j) == i && within(p, i, j, box.L, off, skin_))
        row.push_back(static_cast<std::uint32_t>(j));
    append_row(row);
  }
}

// Cells of side >= max contact distance + skin, at least 3 per side, so the 3 x 3 block around
// a particle holds every partner. Across a y face the block in the other row is centred on the
// particle's Lees-Edwards image, x -/+ offset.
void NeighbourList::collect_with_cells(const Particles& p, const Box& box, std::size_t cells) {
  const std::size_t n = p.size();
  const double L = box.L, half = 0.5 * L, off = box.reduced_offset();
  const double width = L / static_cast<double>(cells);
  auto column_of = [&](double x) {
    auto c = static_cast<std::ptrdiff_t>(std::floor((x + half) / width));
    return std::clamp<std::ptrdiff_t>(c, 0, static_cast<std::ptrdiff_t>(cells) - 1);
  };

  // Counting sort of particles into cells.
  std::vector<std::uint32_t> cell_of(n), cell_start(cells * cells + 1, 0), members(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<std::size_t>(column_of(p.x[i]) +
                                            column_of(p.y[i]) * static_cast<std::ptrdiff_t>(cells));
    cell_of[i] = static_cast<std::uint32_t>(c);
    ++cell_start[c + 1];
  }
  for (std::size_t c = 0; c < cells * cells; ++c) cell_start[c + 1] += cell_start[c];
  {
    std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) members[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }

  const auto nc = static_cast<std::ptrdiff_t>(cells);
  std::vector<std::uint32_t> row;
  for (std::size_t i = 0; i < n; ++i) {
    const std::ptrdiff_t cy = static_cast<std::ptrdiff_t>(cell_of[i]) / nc;
    for (std::ptrdiff_t dr = -1; dr <= 1; ++dr) {
      std::ptrdiff_t ry = cy + dr;
      double x_image = p.x[i];
      if (ry < 0) {
        ry += nc;
        x_image += off;
      } else if (ry >= nc) {
        ry -= nc;
        x_image -= off;
      }
      if (x_image >= half) x_image -= L;
      if (x_image < -half) x_image += L;
      const std::ptrdiff_t cx = column_of(x_image);
      for (std::ptrdiff_t dc = -1; dc <= 1; ++dc) {
        const std::ptrdiff_t rx = (cx + dc + nc) % nc;
        const auto c = static_cast<std::size_t>(ry * nc + rx);
        for (std::uint32_t m = cell_start[c]; m < cell_start[c + 1]; ++m) {
          const std::uint32_t j = members[m];
          if (j != i && owner(i, j) == i && within(p, i, j, L, off, skin_)) row.push_back(j);
        }
      }
    }
    append_row(row);
  }
}

// Rows of the old and the new list are both sorted by j: merge them row by row.
void NeighbourList::carry_history(const std::vector<std::uint32_t>& old_start,
                                  const std::vector<std::uint32_t>& old_partner,
                                  const std::vector<double>& old_delta) {
  delta.assign(partner.size(), 0.0);
  if (old_delta.empty()) return;
  const std::size_t rows = std::min(old_start.size(), row_start.size()) - 1;
  for (std::size_t i = 0; i < rows; ++i) {
    std::uint32_t a = old_start[i];
    const std::uint32_t a_end = old_start[i + 1];
    for (std::uint32_t k = row_start[i]; k < row_start[i + 1] && a < a_end; ++k) {
      while (a < a_end && old_partner[a] < partner[k]) ++a;
      if (a < a_end && old_partner[a] == partner[k]) delta[k] = old_delta[a];
    }
  }
}

void NeighbourList::index_partners(std::size_t n) {
  const std::size_t m = partner.size();
  if (m > 0xffffffffull) throw std::length_error("neighbour list: too many pairs for 32-bit indices");
  partnered_start.assign(n + 1, 0);
  for (std::size_t k = 0; k < m; ++k) ++partnered_start[partner[k] + 1];
  for (std::size_t j = 0; j < n; ++j) partnered_start[j + 1] += partnered_start[j];
  partnered.resize(m);
  std::vector<std::uint32_t> next(partnered_start.begin(), partnered_start.end() - 1);
  for (std::uint32_t k = 0; k < m; ++k) partnered[next[partner[k]]++] = k;  // ascending in k
}

std::ptrdiff_t NeighbourList::find(std::size_t i, std::size_t j) const {
  if (i == j || std::max(i, j) + 1 >= row_start.size()) return -1;
  if (owner(i, j) != i) std::swap(i, j);
  const auto begin = partner.begin() + row_start[i];
  const auto end = partner.begin() + row_start[i + 1];
  const auto it = std::lower_bound(begin, end, static_cast<std::uint32_t>(j));
  return (it != end && *it == j) ? it - partner.begin() : -1;
}

std::size_t NeighbourList::bytes() const {
  return sizeof(std::uint32_t) * (owner_of.capacity() + row_start.capacity() + partner.capacity() +
                                  partnered.capacity() + partnered_start.capacity()) +
         sizeof(double) * (delta.capacity() + reach.capacity() + x_ref.capacity() + y_ref.capacity());
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> brute_force_pairs(const Particles& p,
                                                                         const Box& box,
                                                                         double skin) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  const double off = box.reduced_offset();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if (within(p, i, j, box.L, off, skin))
        pairs.emplace_back(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
  return pairs;
}

}  // namespace fj::dem
