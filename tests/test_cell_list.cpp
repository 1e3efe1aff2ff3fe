// The linked-cell list finds exactly the brute-force neighbours, clamping included.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "grid/cell_list.hpp"

using surfsph::grid::Box;
using surfsph::grid::CellList;

// Cells of the full radius (reach 1, 3 x 3 cells) and of half or a third of it (reach 2
// and 3, as the solver uses): the same neighbours as a brute-force search.
class CellListReach : public ::testing::TestWithParam<int> {};
TEST_P(CellListReach, NeighboursEqualBruteForce) {
  const int reach = GetParam();
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> ux(-0.05, 1.05), uz(-0.05, 0.55);  // some outside the box
  const int n = 3000;
  std::vector<double> x(n), z(n);
  for (int i = 0; i < n; ++i) { x[i] = ux(rng); z[i] = uz(rng); }
  const double radius = 0.026;
  CellList cells(Box{0, 0, 1, 0.5}, radius / reach, reach);
  EXPECT_DOUBLE_EQ(cells.reach_radius(), radius);
  cells.build(x, z);
  long pairs = 0;
  for (int a = 0; a < n; ++a) {
    std::vector<int> found, brute;
    cells.for_each_neighbour(x[a], z[a], radius, x, z, a, [&](int b, double rx, double rz, double r2) {
      found.push_back(b);
      EXPECT_DOUBLE_EQ(rx, x[a] - x[b]);
      EXPECT_DOUBLE_EQ(rz, z[a] - z[b]);
      EXPECT_DOUBLE_EQ(r2, rx * rx + rz * rz);
    });
    for (int b = 0; b < n; ++b) {
      const double dx = x[a] - x[b], dz = z[a] - z[b];
      if (b != a && dx * dx + dz * dz < radius * radius) brute.push_back(b);
    }
    std::sort(found.begin(), found.end());
    ASSERT_EQ(found, brute) << "particle " << a;
    pairs += static_cast<long>(found.size());
  }
  EXPECT_GT(pairs, n);  // the test actually exercised neighbours
}
INSTANTIATE_TEST_SUITE_P(Reach, CellListReach, ::testing::Values(1, 2, 3));

TEST(CellList, SkippedPointsAreNotIndexedAndOrderIsStable) {
  std::vector<double> x{0.1, 0.1, 0.5, 0.11}, z{0.1, 0.1, 0.1, 0.1};
  std::vector<std::uint8_t> skip{0, 1, 0, 0};
  CellList cells(Box{0, 0, 1, 1}, 0.1);
  cells.build(x, z, skip);
  EXPECT_EQ(cells.sorted(), (std::vector<int>{0, 3, 2}));
}

// The solver's use of the list: the points re-ordered to it and renumbered, each point's
// candidates are the index ranges of its build-time cell's rows, and they still hold every
// neighbour after the points move by up to half the skin (cells of (radius + skin) / 2,
// reach 2). Moved by twice the skin, some neighbours fall outside (the check has teeth).
TEST(CellList, RenumberedRowsHoldEveryNeighbourWithinTheSkin) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0.0, 1.0), uz(0.0, 0.5), angle(0.0, 2.0 * 3.141592653589793);
  const int n = 4000;
  const double radius = 0.026, skin = 0.1 * radius / 2;
  std::vector<double> x(n), z(n);
  for (int i = 0; i < n; ++i) { x[i] = ux(rng); z[i] = uz(rng); }
  CellList cells(Box{0, 0, 1, 0.5}, 0.5 * (radius + skin), 2);
  cells.build(x, z);
  EXPECT_FALSE(cells.in_order());
  std::vector<double> xs(n), zs(n);
  for (int k = 0; k < n; ++k) { xs[k] = x[cells.sorted()[k]]; zs[k] = z[cells.sorted()[k]]; }
  cells.renumber();
  ASSERT_TRUE(cells.in_order());
  auto missed_after_moving = [&](double by) {
    std::vector<double> xm = xs, zm = zs;
    for (int k = 0; k < n; ++k) {
      const double t = angle(rng);
      xm[k] += by * std::cos(t); zm[k] += by * std::sin(t);
    }
    long missed = 0, pairs = 0;
    for (int a = 0; a < n; ++a) {
      std::vector<char> candidate(n, 0);
      const CellList::Rows rows = cells.rows_of(cells.cell_at(a));
      for (int k = 0; k < rows.count; ++k)
        for (int b = rows.first[k]; b < rows.last[k]; ++b) candidate[b] = 1;
      for (int b = 0; b < n; ++b) {
        const double dx = xm[a] - xm[b], dz = zm[a] - zm[b];
        if (b == a || dx * dx + dz * dz >= radius * radius) continue;
        ++pairs;
        missed += !candidate[b];
      }
    }
    EXPECT_GT(pairs, n);
    return missed;
  };
  EXPECT_EQ(missed_after_moving(0.0), 0);
  EXPECT_EQ(missed_after_moving(0.5 * skin), 0);
  EXPECT_GT(missed_after_moving(2.0 * skin), 0);
}
