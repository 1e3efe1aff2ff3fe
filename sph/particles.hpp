#pragma once
// Particles as structure-of-arrays. Fluid and boundary particles live in one set, told
// apart by `kind`, so a single cell list serves every interaction; the arrays are
// re-sorted by cell every few steps so that neighbours are close in memory.
#include <array>
#include <cstdint>
#include <vector>

#include "grid/cell_list.hpp"

namespace surfsph::sph {

enum class Kind : std::uint8_t {
  fluid = 0,
  wall = 1,  // fixed boundary particle (dynamic or repulsive, per the case)
  lost = 2,  // left the domain: frozen, skipped by every loop, counted in the summary
};

struct Particles {
  // state
  std::vector<double> x, z, u, w, rho, m;
  // A wall particle's geometry, zero for fluid particles: for repulsive walls the wall's unit
  // normal (into the fluid); for dynamic and mDBC walls the vector from the particle to its
  // ghost node, its mirror image across the wall surface (used by mDBC).
  std::vector<double> nx, nz;
  std::vector<Kind> kind;
  std::vector<std::uint32_t> id;  // stable across re-sorting
  // boundary particles moved by a prescribed motion (the wavemaker): 1 = the paddle, whose
  // particles sit at rest_x + X(t); 0 = fixed
  std::vector<std::uint8_t> moving;
  std::vector<double> rest_x;
  // SPS stress / rho (m^2/s^2) from the previous force evaluation's velocity gradient, used
  // by the next one (the lag DualSPHysics uses: one neighbour pass per evaluation instead of
  // two). Empty without SPS, and empty means "not known yet": the scheme then computes it
  // from the current state with a pass of its own.
  std::vector<double> tau_xx, tau_xz, tau_zz;
  // The renormalised gradient of rho - rho^H(z) (kg/m^4) from the previous evaluation, for the
  // next one's δ-SPH diffusion: the same lag, so the gradient's sums ride in the pair loop.
  // Empty without it, and empty means "not known yet", as for the stress.
  std::vector<double> grho_x, grho_z;
  // What the integrator carries from one step to the next (sph/integrator.hpp: Verlet's
  // u, w, rho one step back; the leapfrog's last rates and the step they allow), kept beside
  // the particles so that it follows every re-sort and goes into checkpoints. Empty means
  // "not known yet": the integrator starts afresh.
  std::vector<std::vector<double>> carried;
  double carried_dt = 0;

  std::size_t size() const { return x.size(); }

  void add(Kind k, double x_, double z_, double m_, double rho_, double nx_ = 0, double nz_ = 0) {
    id.push_back(static_cast<std::uint32_t>(x.size()));
    moving.push_back(0);
    rest_x.push_back(x_);
    x.push_back(x_); z.push_back(z_); u.push_back(0); w.push_back(0);
    rho.push_back(rho_); m.push_back(m_); nx.push_back(nx_); nz.push_back(nz_); kind.push_back(k);
  }

  std::size_t count(Kind k) const {
    std::size_t n = 0;
    for (Kind c : kind) n += (c == k);
    return n;
  }

  // Re-orders every array so that new index i holds old index order[i].
  void permute(const std::vector<int>& order);

  // Frees the spare capacity add() leaves (push_back grows an array up to twice its size).
  void shrink_to_fit();

 private:
  // reused by permute(): after a re-sort each holds the previous order's array, so no
  // re-sort allocates
  std::vector<double> scratch_;
  std::vector<std::uint8_t> scratch_moving_;
  std::vector<Kind> scratch_kind_;
  std::vector<std::uint32_t> scratch_id_;
};

// Builds `cells` on every particle that is not lost (`skip` is reused scratch).
void index_particles(const Particles& P, grid::CellList& cells, std::vector<std::uint8_t>& skip);

// Builds `cells` and re-orders the particles to it (lost ones at the end), so that
// cells.in_order() holds: what the scheme's force evaluation needs. Returns false when
// they were in order already; else `order` holds the permutation applied (new i = old
// order[i]), for arrays kept beside the particles.
bool sort_by_cell(Particles& P, grid::CellList& cells, std::vector<std::uint8_t>& skip, std::vector<int>& order);

// Re-orders one array as Particles::permute does (`scratch` is reused).
void permute_array(std::vector<double>& a, const std::vector<int>& order, std::vector<double>& scratch);

// Time derivatives from one force evaluation, and what the time step needs from it.
struct Rates {
  std::vector<double> ax, az, drho;
  std::vector<double> xu, xw;  // XSPH velocity correction (zero when XSPH is off)
  std::vector<double> tau_xx, tau_xz, tau_zz;  // SPS: the stress this evaluation's gradient gives (else empty)
  std::vector<double> grho_x, grho_z;          // δ-SPH diffusion: this evaluation's density gradient (else empty)
  double acc_max = 0;          // max |a| over fluid particles
  double dt_cv_min = 0;        // min h / (c + max_b |h u_ab.r_ab / (r_ab^2 + eta^2)|)
  // sizes only: the evaluation writes every entry (a serial zero fill here would keep the
  // other threads waiting)
  void resize(std::size_t n) {
    ax.resize(n); az.resize(n); drho.resize(n); xu.resize(n); xw.resize(n);
  }
};

// The fields an evaluation computes for the next one (Particles' and Rates' members of these
// names), with their names and units in checkpoints.
struct LaggedField {
  const char* name;
  const char* units;
};
inline constexpr LaggedField lagged_fields[] = {
    {"tau_xx", "m^2/s^2"}, {"tau_xz", "m^2/s^2"}, {"tau_zz", "m^2/s^2"}, {"grho_x", "kg/m^4"}, {"grho_z", "kg/m^4"}};
template <class T>  // Particles or Rates, in lagged_fields' order
auto lagged(T& t) {
  return std::array<decltype(&t.tau_xx), 5>{&t.tau_xx, &t.tau_xz, &t.tau_zz, &t.grho_x, &t.grho_z};
}

// After an evaluation: the lagged fields it computed become the particles' (used by the next one).
inline void adopt_lagged(Particles& P, Rates& R) {
  const auto p = lagged(P);
  const auto r = lagged(R);
  for (std::size_t k = 0; k < p.size(); ++k)
    if (r[k]->size() == P.size()) p[k]->swap(*r[k]);
}

}  // namespace surfsph::sph
