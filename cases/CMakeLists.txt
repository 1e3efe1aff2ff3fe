# cases: case files (TOML) and the particle set-up they describe.
add_library(surfsph_cases STATIC case_config.cpp case_wavemaker.cpp case_coupling.cpp case_toml.cpp geometry.cpp)
target_link_libraries(surfsph_cases PUBLIC surfsph_sph surfsph_coupling toml11::toml11)
