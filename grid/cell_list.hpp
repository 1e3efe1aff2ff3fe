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
//
// A caller may re-order its own arrays to the list's order (`sorted()`) and then call
// renumber(): sorted position k is point k from then on, so the candidates of a cell are
// `2 reach + 1` contiguous index ranges of the caller's arrays (for_each_row), which the
// solver's pair loop walks with SIMD, with no index indirection.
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
    for_each_row(cell_of(x, z), [&](int first, int last) {
      for (int k = first; k < last; ++k) f(sorted_[k]);
    });
  }

  // The rows of the (2 reach + 1)^2 cells around `cell`: the candidates are the sorted
  // positions [first[k], last[k]) for k < count (cells of one row are contiguous in the
  // sorted order). A plain struct, not a callback, so that hot loops over it stay in one
  // function the compiler can vectorise.
  static constexpr int max_reach = 3;
  struct Rows {
    int count = 0;
    int first[2 * max_reach + 1], last[2 * max_reach + 1];
  };
  Rows rows_of(int cell) const {
    const int cx = cell % nx_, cz = cell / nx_;
    const int x0 = std::max(cx - reach_, 0), x1 = std::min(cx + reach_, nx_ - 1);
    const int z0 = std::max(cz - reach_, 0), z1 = std::min(cz + reach_, nz_ - 1);
    Rows r;
    for (int jz = z0; jz <= z1; ++jz, ++r.count) {
      r.first[r.count] = start_[jz * nx_ + x0];
      r.last[r.count] = start_[jz * nx_ + x1 + 1];
    }
    return r;
  }
  template <class F>
  void for_each_row(int cell, F&& f) const {
    const Rows r = rows_of(cell);
    for (int k = 0; k < r.count; ++k) f(r.first[k], r.last[k]);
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
  // The cell of sorted position k (the cell its point was in when the list was built).
  int cell_at(int k) const { return sorted_cell_[k]; }
  // The caller has re-ordered its arrays so that point sorted()[k] is now point k.
  void renumber();
  // Sorted position k is point k for every indexed point (after renumber(), or a build on
  // points already in cell order).
  bool in_order() const { return in_order_; }
  std::size_t indexed() const { return sorted_.size(); }
  int nx() const { return nx_; }
  int nz() const { return nz_; }
  double cell_size() const { return cell_size_; }
  double reach_radius() const { return cell_size_ * reach_; }  // the largest radius a query covers
  const Box& box() const { return box_; }

 private:
  static int clamp_index(int i, int n) { return i < 0 ? 0 : (i >= n ? n - 1 : i); }
  Box box_;
  double cell_size_ = 1, inv_cell_ = 1;
  int nx_ = 1, nz_ = 1;  // nz_: the rows in use, up to the highest indexed point's (build())
  int nz_box_ = 1;       // the box's rows
  int reach_ = 1;
  std::vector<int> start_;   // nx*nz + 1 offsets into sorted_ (nz: the rows in use)
  std::vector<int> sorted_;  // point indices, by cell
  std::vector<int> sorted_cell_;  // the cell of each sorted position
  bool in_order_ = false;
  std::vector<int> cell_index_;  // scratch: cell of each point
};

}  // namespace surfsph::grid
