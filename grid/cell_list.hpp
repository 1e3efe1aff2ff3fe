#pragma once
// grid/: the bottom layer of surfsph.
//
// CellList is the one linked-cell list of the project: the solver's neighbour search and
// the particle-to-grid projection both walk it. Square cells over a fixed box; a query looks
// `reach` cells either side, so a cell of side >= radius / reach finds every neighbour (the
// solver uses cells of half the support and reach 2: 25 h^2 of candidates for the 4 pi h^2
// of the support, against 36 h^2 with 3 x 3 cells of the full support); particles outside the box are clamped into the edge cells,
// which only merges cells and so never hides a neighbour.
//
// The list is built with a stable counting sort, so the neighbour order (and therefore
// every gather-style sum over neighbours) is the same whatever the thread count.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace surfsph::grid {

struct Box {
  double x_min = 0, z_min = 0, x_max = 1, z_max = 1;
};

class CellList {
 public:
  CellList() = default;
  // `cell_size` must be at least the interaction radius divided by `reach`.
  CellList(const Box& box, double cell_size, int reach = 1);

  // Sorts the point indices by cell. Points with skip[i] != 0 (if given) are left out.
  void build(std::span<const double> x, std::span<const double> z,
             std::span<const std::uint8_t> skip = {});

  int cell_x(double x) const { return clamp_index(static_cast<int>(std::floor((x - box_.x_min) * inv_cell_)), nx_); }
  int cell_z(double z) const { return clamp_index(static_cast<int>(std::floor((z - box_.z_min) * inv_cell_)), nz_); }
  int cell_of(double x, double z) const { return cell_z(z) * nx_ + cell_x(x); }

  // Calls f(j) for every indexed point j in the (2 reach + 1)^2 cells around (x, z), cell by
  // cell in a fixed order: candidates, not yet filtered by distance.
  template <class F>
  void for_each_candidate(double x, double z, F&& f) const {
    const int cx = cell_x(x), cz = cell_z(z);
    const int x0 = std::max(cx - reach_, 0), x1 = std::min(cx + reach_, nx_ - 1);
    const int z0 = std::max(cz - reach_, 0), z1 = std::min(cz + reach_, nz_ - 1);
    for (int jz = z0; jz <= z1; ++jz) {
      // cells of one row are contiguous in the sorted order: one range per row
      const int first = start_[jz * nx_ + x0], last = start_[jz * nx_ + x1 + 1];
      for (int k = first; k < last; ++k) f(sorted_[k]);
    }
  }

  // Calls f(j, rx, rz, r2) for every indexed point j != self within `radius` of (x, z),
  // with (rx, rz) = (x, z) - (x_j, z_j).
  template <class F>
  void for_each_neighbour(double x, double z, double radius, std::span<const double> xs,
                          std::span<const double> zs, int self, F&& f) const {
    const double r2_max = radius * radius;
    for_each_candidate(x, z, [&](int j) {
      const double rx = x - xs[j], rz = z - zs[j];
      const double r2 = rx * rx + rz * rz;
      if (r2 < r2_max && j != self) f(j, rx, rz, r2);
    });
  }

  // The cell-sorted order of the indexed points (used to re-sort particle arrays).
  const std::vector<int>& sorted() const { return sorted_; }
  int nx() const { return nx_; }
  int nz() const { return nz_; }
  double cell_size() const { return cell_size_; }
  double reach_radius() const { return cell_size_ * reach_; }  // the largest radius a query covers
  const Box& box() const { return box_; }

 private:
  static int clamp_index(int i, int n) { return i < 0 ? 0 : (i >= n ? n - 1 : i); }
  Box box_;
  double cell_size_ = 1, inv_cell_ = 1;
  int nx_ = 1, nz_ = 1;
  int reach_ = 1;
  std::vector<int> start_;   // nx*nz + 1 offsets into sorted_
  std::vector<int> sorted_;  // point indices, by cell
  std::vector<int> cell_index_;  // scratch: cell of each point
  std::vector<int> scratch_fill_;
};

}  // namespace surfsph::grid
