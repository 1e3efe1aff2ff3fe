# coupling: particles projected onto the background grid and gauges (SPEC §3), filled by
# the coupling issue. Until then it only builds.
add_library(surfsph_coupling INTERFACE)
target_include_directories(surfsph_coupling INTERFACE ${PROJECT_SOURCE_DIR})
# HDF5 for the gauge and grid series of the coupling issue
target_link_libraries(surfsph_coupling INTERFACE surfsph_sph surfsph_grid HDF5::HDF5)
