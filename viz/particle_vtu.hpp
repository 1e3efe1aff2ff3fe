#pragma once
// Particles as VTK XML UnstructuredGrid (.vtu), binary, zlib-compressed, one vertex cell
// per particle. The x-z plane of the flume is stored as VTK's x-y plane (points
// (x, z, 0), velocity (u, w, 0)) so ParaView's 2-D view shows z up. Field data holds
// TimeValue (s) and, per array, its units.
#include <filesystem>
#include <string>
#include <vector>

#include "sph/eos_tait.hpp"
#include "sph/particles.hpp"

namespace surfsph::viz {

struct ParticleFieldsOut {
  std::vector<std::string> names;          // from cases::known_particle_fields()
  const std::vector<double>* vorticity = nullptr;  // required if "vorticity" is asked for
  double particle_spacing = 0;  // dx, stored as field data for renderers (0: not stored)
};

void write_particles_vtu(const std::filesystem::path& file, const sph::Particles& P, const sph::TaitEos& eos,
                         double time, const ParticleFieldsOut& fields);

}  // namespace surfsph::viz
