#pragma once
// Gauges: named vertical columns of nodes at fixed x, spaced dx from the bed up to z_top
// (above the highest crest), projected like the grid (projector.hpp). Per sample each
// gauge gives the projected fields at its nodes and:
//   eta_top    the top fluid particle's height + dx/2 (SPEC §3, the seed study's
//              definition), among the particles within dx of the gauge's x: a band two
//              particle columns wide, so that a gauge between two columns always holds
//              one (with dx/2, a gauge midway reads a row low whenever the surface
//              particles drift apart: 8.8 mm errors in the still tank);
//   eta_kernel the highest level where the column's kernel sum crosses 0.5 going up,
//              linearly interpolated between nodes (smoother: it sees every particle in
//              the kernel support, not one);
//   U          the depth-averaged u from the bed to eta_kernel (trapezoidal over the
//              wet nodes, the last part up to eta_kernel at the top wet node's value).
//   Q          the volume flux per unit width through the section, from the particles:
//              sum_p (m_p/rho0) u_p W1(x - x_p), W1 the 1-D cubic B-spline with the run's h
//              (support 2h). Particle mass is conserved, so the time mean of Q is the mean
//              flux through the section (zero in a closed flume at steady state). The sum
//              of the column's u up to eta_kernel is not: at a steep bore face a node whose
//              kernel sum is just over 0.5 counts as full of the face's fast water (in a
//              10 mm flume run it made the mean flux +4e-3 m^2/s in the surf zone, where
//              the particles' volume budget gives -4.5e-4).
// A gauge with no fluid over it (a dry swash gauge) reads NaN for all three.
#include <string>
#include <vector>

#include "coupling/projector.hpp"
#include "grid/grid.hpp"

namespace surfsph::coupling {

struct GaugeSpec {
  std::string name;
  double x = 0;
};

struct GaugeColumn {
  std::string name;
  double x = 0, z_bed = 0;
  grid::GridSpec nodes;  // nx = 1, z0 = z_bed
};

// Columns from the bed (z_bed at x) to z_top, spaced dz.
GaugeColumn make_column(const GaugeSpec& g, double z_bed, double z_top, double dz);

struct GaugeSample {
  double eta_top = 0, eta_kernel = 0, U = 0, Q = 0;
  grid::NodeFields column;  // "u" must be among the projected fields for U
};

// eta_kernel and U from a projected column (NaN if the column is dry).
double kernel_sum_level(const grid::NodeFields& column, double level = 0.5);
double depth_averaged(const grid::NodeFields& column, const std::string& field, double z_top);

// eta_kernel at any x, the column from z_bed to z_top (spaced dz) projected afresh: a gauge
// that moves (the absorbing paddle's, sph/paddle_absorption_schaffer2000.hpp). NaN if dry.
double surface_level_at(const Projector& projector, const ParticleSource& src, double x, double z_bed, double z_top, double dz);

// The top fluid particle's height + dx/2 within |x_p - x| <= dx for every gauge, in one
// pass over the particles (NaN for a gauge with none).
std::vector<double> top_particle_levels(const std::vector<GaugeColumn>& gauges, const sph::Particles& P, double dx);

// Q for every gauge (0 where no fluid is within 2h), in one pass over the particles.
std::vector<double> volume_fluxes(const std::vector<GaugeColumn>& gauges, const sph::Particles& P, double h, double rho0);

}  // namespace surfsph::coupling
