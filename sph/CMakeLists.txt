# sph: the weakly compressible SPH solver (SPEC §2). Uses grid's cell list.
add_library(surfsph_sph STATIC particles.cpp scheme.cpp scheme_dynamic.cpp scheme_mdbc.cpp scheme_repulsive.cpp integrator.cpp symplectic_integrator.cpp leapfrog_integrator.cpp verlet_integrator.cpp simulation.cpp piston_wavemaker.cpp jonswap_spectrum.cpp paddle_absorption_schaffer2000.cpp)
target_link_libraries(surfsph_sph PUBLIC surfsph_grid)
