#include "sph/particles.hpp"

#include <cstddef>

namespace surfsph::sph {

namespace {
template <class T>
void apply(std::vector<T>& a, const std::vector<int>& order, std::vector<T>& scratch) {
  scratch.resize(a.size());
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(order.size());
  // in parallel: with the pair pass in SIMD, a serial re-sort is a visible part of a step, the second core idle
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) scratch[i] = a[order[i]];
  a.swap(scratch);
}
}  // namespace

void index_particles(const Particles& P, grid::CellList& cells, std::vector<std::uint8_t>& skip) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(P.size());
  skip.resize(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) skip[i] = P.kind[i] == Kind::lost;
  cells.build(P.x, P.z, skip);
}

bool sort_by_cell(Particles& P, grid::CellList& cells, std::vector<std::uint8_t>& skip, std::vector<int>& order) {
  index_particles(P, cells, skip);
  if (cells.in_order()) return false;
  order.assign(cells.sorted().begin(), cells.sorted().end());
  for (std::size_t i = 0; i < P.size(); ++i)
    if (skip[i]) order.push_back(static_cast<int>(i));  // lost particles go to the end
  P.permute(order);
  cells.renumber();
  return true;
}

void permute_array(std::vector<double>& a, const std::vector<int>& order, std::vector<double>& scratch) {
  apply(a, order, scratch);
}

void Particles::permute(const std::vector<int>& order) {
  for (auto* a : {&x, &z, &u, &w, &rho, &m, &nx, &nz, &rest_x}) apply(*a, order, scratch_);
  for (auto* a : lagged(*this))
    if (a->size() == size()) apply(*a, order, scratch_);
  for (auto& a : carried)
    if (a.size() == size()) apply(a, order, scratch_);
  apply(moving, order, scratch_moving_);
  apply(kind, order, scratch_kind_);
  apply(id, order, scratch_id_);
}

void Particles::shrink_to_fit() {
  for (auto* a : {&x, &z, &u, &w, &rho, &m, &nx, &nz, &rest_x}) a->shrink_to_fit();
  for (auto* a : lagged(*this)) a->shrink_to_fit();
  for (auto& a : carried) a.shrink_to_fit();
  kind.shrink_to_fit(); id.shrink_to_fit(); moving.shrink_to_fit();
}

}  // namespace surfsph::sph
