# analysis: measurements from runs (reference comparisons now; wave and turbulence
# statistics and spectra with later issues). Uses grid only.
add_library(surfsph_analysis STATIC series.cpp table.cpp waves.cpp overturn.cpp ensemble.cpp spectrum.cpp phase_accumulator.cpp reflection.cpp irregular.cpp)
# FFTW for the spectra of the turbulence issue
target_link_libraries(surfsph_analysis PUBLIC surfsph_grid PkgConfig::FFTW3)
