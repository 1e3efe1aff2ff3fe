#pragma once
// coupling/: from particles to the Eulerian fields surf-zone studies use (SPEC §3).
// Each output step the particles are projected onto the background grid and the gauges:
// convolution in the water column, a truncated Shepard average near the free surface,
// dry nodes masked. It walks the solver's cell list (grid/) with the solver's kernel
// (sph/), and keeps its samples in HDF5 series files (grid/series_file.hpp).
//   projector.hpp  node stencils and the two branches
//   gauges.hpp     gauge columns, eta (top particle, kernel-sum level), depth averages
//   coupler.hpp    one run's grid and gauges from its case, and their HDF5 recorders
#include "coupling/coupler.hpp"
#include "coupling/gauges.hpp"
#include "coupling/projector.hpp"
