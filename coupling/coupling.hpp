#pragma once
// coupling/: each output step, particles are projected onto the background grid and the
// gauges (SPEC §3): convolution in the water column, a truncated Shepard average near the
// free surface, dry nodes masked. It walks the solver's cell list (grid/) with the
// solver's kernel (sph/). Filled by the coupling issue.
