#include "analysis/overturn.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace surfsph::analysis {

namespace {

// Cell states of the occupancy grid (steps 1-4).
enum : std::uint8_t { kEmpty = 0, kSpray = 1, kBody = 2, kGround = 3, kExterior = 4, kPocket = 5 };

void check(const OverturnOptions& o) {
  const auto bad = [](const std::string& why) { throw std::invalid_argument("detect_overturn: " + why); };
  for (double v : {o.x0, o.x1, o.z0, o.z1, o.cell, o.seed_level})
    if (!std::isfinite(v)) bad("the window, cell and seed level must be finite");
  if (!(o.x1 > o.x0) || !(o.z1 > o.z0)) bad("the window must have x1 > x0 and z1 > z0");
  if (!(o.cell > 0)) bad("the cell must be > 0");
  if ((o.x1 - o.x0) / o.cell * ((o.z1 - o.z0) / o.cell) > 1e8) bad("more than 1e8 cells");
  if (o.min_gap < 1 || o.min_columns < 1 || o.min_pocket < 1) bad("min_gap, min_columns and min_pocket must be >= 1");
}

class Grid {
 public:
  Grid(const OverturnOptions& o)
      : nx_(std::max(1, int(std::ceil((o.x1 - o.x0) / o.cell - 1e-9)))),
        nz_(std::max(1, int(std::ceil((o.z1 - o.z0) / o.cell - 1e-9)))),
        s_(std::size_t(nx_) * std::size_t(nz_), kEmpty) {}
  int nx() const { return nx_; }
  int nz() const { return nz_; }
  std::uint8_t& at(int i, int k) { return s_[std::size_t(k) * std::size_t(nx_) + std::size_t(i)]; }
  bool inside(int i, int k) const { return i >= 0 && i < nx_ && k >= 0 && k < nz_; }
  std::size_t index(int i, int k) const { return std::size_t(k) * std::size_t(nx_) + std::size_t(i); }

  // Flood fill from the cells in `stack` (already marked `to`) through cells in state
  // `from`, 4- or 8-connected; returns the cells reached, in `reached` if given.
  std::size_t fill(std::vector<std::size_t>& stack, std::uint8_t from, std::uint8_t to, bool eight,
                   std::vector<std::size_t>* reached = nullptr) {
    static constexpr int d4[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    static constexpr int d8[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
    std::size_t n = 0;
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      stack.pop_back();
      ++n;
      if (reached) reached->push_back(c);
      const int i = int(c % std::size_t(nx_)), k = int(c / std::size_t(nx_));
      const int m = eight ? 8 : 4;
      for (int d = 0; d < m; ++d) {
        const int a = i + (eight ? d8[d][0] : d4[d][0]), b = k + (eight ? d8[d][1] : d4[d][1]);
        if (!inside(a, b) || at(a, b) != from) continue;
        at(a, b) = to;
        stack.push_back(index(a, b));
      }
    }
    return n;
  }

 private:
  int nx_, nz_;
  std::vector<std::uint8_t> s_;
};

}  // namespace

Overturn detect_overturn(const std::vector<double>& x, const std::vector<double>& z, const OverturnOptions& o) {
  if (x.size() != z.size())
    throw std::invalid_argument("detect_overturn: " + std::to_string(x.size()) + " x but " + std::to_string(z.size()) + " z");
  check(o);
  Grid g(o);
  const int nx = g.nx(), nz = g.nz();
  const double c = o.cell;
  const auto centre_x = [&](int i) { return o.x0 + (i + 0.5) * c; };
  const auto centre_z = [&](int k) { return o.z0 + (k + 0.5) * c; };

  // 1. occupancy, over whole cells: a last column or row cut at x1 or z1 would be partly
  //    empty in the middle of the water
  const double xe = o.x0 + nx * c, ze = o.z0 + nz * c;
  std::vector<std::size_t> cell_of(x.size(), SIZE_MAX);
  for (std::size_t p = 0; p < x.size(); ++p) {
    if (!(x[p] >= o.x0 && x[p] < xe && z[p] >= o.z0 && z[p] < ze)) continue;
    const int i = std::min(nx - 1, int((x[p] - o.x0) / c)), k = std::min(nz - 1, int((z[p] - o.z0) / c));
    g.at(i, k) = kSpray;  // occupied; the main body is sorted out next
    cell_of[p] = g.index(i, k);
  }
  // 2. the main body, from the lowest occupied cell of each column below the seed level
  std::vector<std::size_t> stack;
  for (int i = 0; i < nx; ++i)
    for (int k = 0; k < nz && centre_z(k) < o.seed_level; ++k)
      if (g.at(i, k) != kEmpty) {
        if (g.at(i, k) == kSpray) g.at(i, k) = kBody, stack.push_back(g.index(i, k));
        break;
      }
  g.fill(stack, kSpray, kBody, true);
  // 3. ground: below each column's lowest main-body cell
  std::vector<int> lowest(std::size_t(nx), nz);
  for (int i = 0; i < nx; ++i) {
    for (int k = 0; k < nz; ++k)
      if (g.at(i, k) == kBody) { lowest[std::size_t(i)] = k; break; }
    if (lowest[std::size_t(i)] < nz)
      for (int k = 0; k < lowest[std::size_t(i)]; ++k) g.at(i, k) = kGround;
  }
  // spray is air from here on
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i)
      if (g.at(i, k) == kSpray) g.at(i, k) = kEmpty;
  // 4. exterior air, from the top row
  for (int i = 0; i < nx; ++i)
    if (g.at(i, nz - 1) == kEmpty) g.at(i, nz - 1) = kExterior, stack.push_back(g.index(i, nz - 1));
  g.fill(stack, kEmpty, kExterior, false);

  Overturn r;
  // 5. overhung columns: >= min_gap exterior cells right under a main-body cell (the
  //    highest such gap of the column: the jet's underside)
  std::vector<int> jet_k(std::size_t(nx), -1);
  for (int i = 0; i < nx; ++i) {
    int run = 0;
    for (int k = 0; k < nz; ++k) {
      const std::uint8_t s = g.at(i, k);
      if (s == kBody && run >= o.min_gap) jet_k[std::size_t(i)] = k;
      run = s == kExterior ? run + 1 : 0;
    }
  }
  // 6. the longest run of adjacent overhung columns (the offshore-most of equal ones)
  int best_begin = -1, best_len = 0;
  for (int i = 0; i < nx;) {
    if (jet_k[std::size_t(i)] < 0) { ++i; continue; }
    int j = i;
    while (j < nx && jet_k[std::size_t(j)] >= 0) ++j;
    if (j - i > best_len) best_begin = i, best_len = j - i;
    i = j;
  }
  if (best_len >= o.min_columns) {
    const int tip = best_begin + best_len - 1;
    r.overhung_columns = best_len;
    r.toe_x = centre_x(best_begin);
    r.tip_x = centre_x(tip);
    r.tip_z = centre_z(jet_k[std::size_t(tip)]);
  }
  // 7. enclosed pockets: what is left empty
  std::vector<std::size_t> reached;
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      if (g.at(i, k) != kEmpty) continue;
      g.at(i, k) = kPocket;
      stack.push_back(g.index(i, k));
      reached.clear();
      const std::size_t n = g.fill(stack, kEmpty, kPocket, false, &reached);
      if (n < std::size_t(o.min_pocket) || int(n) < r.pocket_cells) continue;
      int shore = 0;
      for (std::size_t cc : reached) shore = std::max(shore, int(cc % std::size_t(nx)));
      if (int(n) > r.pocket_cells || centre_x(shore) > r.pocket_x) r.pocket_cells = int(n), r.pocket_x = centre_x(shore);
    }
  // 8. the crest: the highest main-body particle
  for (std::size_t p = 0; p < x.size(); ++p) {
    const std::size_t cc = cell_of[p];
    if (cc == SIZE_MAX || g.at(int(cc % std::size_t(nx)), int(cc / std::size_t(nx))) != kBody) continue;
    if (!(z[p] <= r.crest_z)) r.crest_z = z[p], r.crest_x = x[p];  // (the first comparison is with NaN)
  }
  return r;
}

std::vector<OverturnEpisode> overturn_episodes(const std::vector<OverturnSample>& s, double period, double t_start, int min_pocket) {
  if (!(period > 0) || !std::isfinite(period)) throw std::invalid_argument("overturn_episodes: the period must be > 0");
  if (min_pocket < 1) throw std::invalid_argument("overturn_episodes: min_pocket must be >= 1");
  for (std::size_t i = 1; i < s.size(); ++i)
    if (!(s[i].t > s[i - 1].t))
      throw std::invalid_argument("overturn_episodes: t is not increasing at sample " + std::to_string(i) + " (t = " + std::to_string(s[i].t) + " s)");
  // the episodes' first snapshots, over the whole series (an overturn going on at t_start
  // belongs to an episode that started before it)
  // One plunge per wave period: windows of one period from a quarter period before the first
  // overturn; the first overturn in a window starts its episode (a bore overturning again
  // further up the beach, later in the same period, does not start another).
  std::vector<std::size_t> first;
  double t_window = 0;
  long window = -1;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s[i].o.overturned()) continue;
    if (first.empty()) t_window = s[i].t - 0.25 * period;
    const long k = static_cast<long>(std::floor((s[i].t - t_window) / period));
    if (k != window) first.push_back(i), window = k;
  }
  std::vector<OverturnEpisode> out;
  for (std::size_t e = 0; e < first.size(); ++e) {
    const std::size_t i0 = first[e];
    if (s[i0].t < t_start) continue;
    // the episode's wave: up to the next episode, and no longer than a period (a pocket a
    // later wave leaves is not this jet's touchdown)
    std::size_t end = e + 1 < first.size() ? first[e + 1] : s.size();
    for (std::size_t i = i0; i < end; ++i)
      if (s[i].t >= s[i0].t + period) { end = i; break; }
    OverturnEpisode ep;
    ep.t_start = s[i0].t;
    ep.x_p = s[i0].o.toe_x;
    ep.crest_z = s[i0].o.crest_z;
    std::size_t last = i0;
    for (std::size_t i = i0; i < end; ++i) {
      const Overturn& o = s[i].o;
      if (o.overturned()) {
        last = i;
        ep.max_overhung_columns = std::max(ep.max_overhung_columns, o.overhung_columns);
        continue;
      }
      if (o.pocket_cells >= min_pocket && o.pocket_x > ep.x_p) {
        ep.t_touchdown = s[i].t;
        ep.x_touchdown = s[last].o.tip_x;
        ep.touchdown_pocket_x = o.pocket_x;
        break;
      }
    }
    ep.t_last_overturned = s[last].t;
    out.push_back(ep);
  }
  return out;
}

}  // namespace surfsph::analysis
