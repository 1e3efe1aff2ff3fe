#include "grid/cell_list.hpp"

#include <algorithm>
#include <stdexcept>

namespace surfsph::grid {

CellList::CellList(const Box& box, double cell_size, int reach)
    : box_(box), cell_size_(cell_size), inv_cell_(1.0 / cell_size), reach_(reach) {
  if (!(cell_size > 0)) throw std::invalid_argument("CellList: cell size must be positive");
  if (reach < 1 || reach > max_reach) throw std::invalid_argument("CellList: reach must be 1, 2 or 3");
  nx_ = std::max(1, static_cast<int>(std::ceil((box.x_max - box.x_min) * inv_cell_)));
  nz_box_ = std::max(1, static_cast<int>(std::ceil((box.z_max - box.z_min) * inv_cell_)));
  nz_ = 1;  // empty until build(): one row of empty cells
  start_.assign(static_cast<std::size_t>(nx_) + 1, 0);
}

void CellList::build(std::span<const double> x, std::span<const double> z, std::span<const std::uint8_t> skip) {
  const int n = static_cast<int>(x.size());
  cell_index_.resize(n);
  // cells only up to the highest indexed point's row: a box with room for splashes above the
  // water would otherwise hold ~10 empty cells per particle. A query above that row clamps
  // to it, and still sees every point within reach_radius() (they all lie at or below it).
  // The per-point passes run in parallel (serial, they left the second thread waiting); the
  // counting sort's integer passes stay serial, so the order is the same for any thread count.
  nz_ = nz_box_;
  int top = 0;
#pragma omp parallel for schedule(static) reduction(max : top)
  for (int i = 0; i < n; ++i)
    if (skip.empty() || !skip[i]) top = std::max(top, cell_z(z[i]));
  nz_ = top + 1;
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) cell_index_[i] = !skip.empty() && skip[i] ? -1 : cell_of(x[i], z[i]);
  start_.assign(static_cast<std::size_t>(nx_) * nz_ + 1, 0);
  int indexed = 0;
  for (int i = 0; i < n; ++i)
    if (cell_index_[i] >= 0) { ++start_[cell_index_[i] + 1]; ++indexed; }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  sorted_.resize(indexed);
  // stable counting sort, its cursors in start_ itself (no second array per cell: the box's
  // cells outnumber the particles): filling cell c walks start_[c] up to the next cell's
  // start, so afterwards start_[c] holds what start_[c + 1] held, and a shift restores it
  for (int i = 0; i < n; ++i)
    if (cell_index_[i] >= 0) sorted_[start_[cell_index_[i]]++] = i;
  for (std::size_t c = start_.size() - 1; c > 0; --c) start_[c] = start_[c - 1];
  start_[0] = 0;
  sorted_cell_.resize(indexed);
  int out_of_order = 0;
#pragma omp parallel for schedule(static) reduction(max : out_of_order)
  for (int k = 0; k < indexed; ++k) {
    sorted_cell_[k] = cell_index_[sorted_[k]];
    if (sorted_[k] != k) out_of_order = 1;
  }
  in_order_ = !out_of_order;
}

void CellList::renumber() {
  for (int k = 0; k < static_cast<int>(sorted_.size()); ++k) sorted_[k] = k;
  in_order_ = true;
}

}  // namespace surfsph::grid
