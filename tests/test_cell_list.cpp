// The linked-cell list finds exactly the brute-force neighbours, clamping included; so does
// the solver's neighbour list built from its rows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <omp.h>

#include "grid/cell_list.hpp"
#include "sph/neighbour_list.hpp"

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

// The build's per-point passes run in parallel: for 1, 2 and 3 threads the order is the
// stable sort's (by cell, then by index), skipped points are left out, and every point's
// candidates are exactly the points of its 3 x 3 cells.
TEST(CellList, ParallelBuildEqualsTheStableSortForAnyThreadCount) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(-0.1, 1.1), uz(0.0, 0.45);
  const int n = 30011;  // not a multiple of the thread counts
  std::vector<double> x(n), z(n);
  std::vector<std::uint8_t> skip(n, 0);
  for (int i = 0; i < n; ++i) {
    x[i] = ux(rng); z[i] = uz(rng);
    skip[i] = i % 17 == 3;
  }
  const Box box{0, 0, 1, 1};
  const double h = 0.02;
  // the reference: indices sorted by (cell, index), cells of h from the box's corner
  const int nx = 50;
  auto cx_of = [&](int i) { return std::clamp(static_cast<int>(std::floor(x[i] / h)), 0, nx - 1); };
  auto cz_of = [&](int i) { return static_cast<int>(std::floor(z[i] / h)); };
  auto cell_of = [&](int i) { return cz_of(i) * nx + cx_of(i); };
  std::vector<int> expected;
  for (int i = 0; i < n; ++i)
    if (!skip[i]) expected.push_back(i);
  std::stable_sort(expected.begin(), expected.end(), [&](int a, int b) { return cell_of(a) < cell_of(b); });
  for (int threads : {1, 2, 3}) {
    CellList cells(box, h);
    omp_set_num_threads(threads);
    cells.build(x, z, skip);
    omp_set_num_threads(2);
    ASSERT_EQ(cells.nx(), nx);
    ASSERT_EQ(cells.sorted(), expected) << threads << " threads";
    for (int k = 0; k < static_cast<int>(expected.size()); ++k) ASSERT_EQ(cells.cell_at(k), cell_of(expected[k]));
    EXPECT_FALSE(cells.in_order());
    // the cell offsets: a point's candidates are exactly the indexed points of its 3 x 3 cells
    for (int k = 0; k < static_cast<int>(expected.size()); k += 97) {
      const int a = expected[k];
      std::vector<int> found, brute;
      cells.for_each_candidate(x[a], z[a], [&](int j) { found.push_back(j); });
      for (int j : expected)
        if (std::abs(cx_of(j) - cx_of(a)) <= 1 && std::abs(cz_of(j) - cz_of(a)) <= 1) brute.push_back(j);
      std::sort(found.begin(), found.end());
      std::sort(brute.begin(), brute.end());
      ASSERT_EQ(found, brute) << threads << " threads, point " << a;
    }
  }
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

// A box with room for splashes far above the water: the list keeps cells only up to the
// highest point's row (memory follows the water, not the box), and a query above those rows
// still finds exactly the brute-force neighbours.
TEST(CellList, RowsStopAtTheHighestPointAndQueriesAboveThemStillFindAll) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(0.0, 1.0), uz(0.0, 0.3);
  const int n = 2000;
  const double radius = 0.026;
  std::vector<double> x(n), z(n);
  for (int i = 0; i < n; ++i) { x[i] = ux(rng); z[i] = uz(rng); }
  CellList cells(Box{0, 0, 1, 3.0}, radius / 2, 2);
  cells.build(x, z);
  const double z_top = *std::max_element(z.begin(), z.end());
  EXPECT_EQ(cells.nz(), static_cast<int>(std::floor(z_top / (radius / 2))) + 1);
  std::uniform_real_distribution<double> qz(0.25, 0.3 + 1.5 * radius);
  long found_total = 0;
  for (int q = 0; q < 500; ++q) {
    const double xq = ux(rng), zq = qz(rng);
    std::vector<int> found, brute;
    cells.for_each_neighbour(xq, zq, radius, x, z, -1, [&](int b, double, double, double) { found.push_back(b); });
    for (int b = 0; b < n; ++b) {
      const double dx = xq - x[b], dz = zq - z[b];
      if (dx * dx + dz * dz < radius * radius) brute.push_back(b);
    }
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, brute) << "query at (" << xq << ", " << zq << ")";
    found_total += static_cast<long>(found.size());
  }
  EXPECT_GT(found_total, 500);
  // points moving up: the next build takes more rows
  for (double& zi : z) zi += 0.5;
  cells.build(x, z);
  EXPECT_EQ(cells.nz(), static_cast<int>(std::floor((z_top + 0.5) / (radius / 2))) + 1);
}

// The solver's neighbour list (sph/neighbour_list.hpp): every candidate range, of every length
// around the SIMD width (0-41: whole blocks of 4 or 8 and every remainder), with and without
// the particle itself in it, gives exactly the brute-force neighbours in ascending order, and
// writes no further than its documented append_overrun entries past them.
TEST(NeighbourList, AppendInSupportEqualsBruteForceForEveryRangeLength) {
  using surfsph::sph::ListIndex;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 0.1);
  const int n = 400;
  const double radius = 0.026, r2_max = radius * radius;
  std::vector<double> x(n), z(n);
  for (int i = 0; i < n; ++i) { x[i] = u(rng); z[i] = u(rng); }
  x[5] = x[0] + radius; z[5] = z[0];  // on the edge of particle 0's support (to round-off)
  constexpr ListIndex guard = -7;
  long listed = 0;
  for (int a = 0; a < n; a += 7) {
    for (ListIndex first = 0; first < 60; first += 5) {
      for (ListIndex len = 0; len <= 41 && first + len <= n; ++len) {
        const ListIndex last = first + len;
        std::vector<ListIndex> brute;
        for (ListIndex b = first; b < last; ++b) {
          const double rx = x[a] - x[b], rz = z[a] - z[b];
          if (b != a && rx * rx + rz * rz < r2_max) brute.push_back(b);
        }
        for (int variant = 0; variant < 2; ++variant) {
          std::vector<ListIndex> nb(2 + 64, guard);  // two entries already in the list
          nb[0] = 1000; nb[1] = 1001;
          const int m = variant == 0
              ? surfsph::sph::append_in_support(x.data(), z.data(), x[a], z[a], r2_max, a, first, last, nb.data(), 2)
              : surfsph::sph::append_in_support_portable(x.data(), z.data(), x[a], z[a], r2_max, a, first, last, nb.data(), 2);
          ASSERT_EQ(m, 2 + static_cast<int>(brute.size())) << "a " << a << " [" << first << ", " << last << ")";
          EXPECT_EQ(nb[0], 1000);
          EXPECT_EQ(nb[1], 1001);
          for (std::size_t k = 0; k < brute.size(); ++k) EXPECT_EQ(nb[2 + k], brute[k]);
          for (std::size_t k = 2 + len + surfsph::sph::append_overrun; k < nb.size(); ++k) EXPECT_EQ(nb[k], guard);
          listed += m - 2;
        }
      }
    }
  }
  EXPECT_GT(listed, 10000);  // the ranges do hold neighbours
}
