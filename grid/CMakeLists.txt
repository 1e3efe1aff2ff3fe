# grid: the bottom layer. The linked-cell list shared by the solver and the coupling, the
# background Cartesian grid with its fields and finite-difference operators, and the
# HDF5 series files that store gauge and grid samples.
add_library(surfsph_grid STATIC cell_list.cpp finite_difference.cpp series_file.cpp)
target_include_directories(surfsph_grid PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(surfsph_grid PUBLIC Eigen3::Eigen PRIVATE HDF5::HDF5)
if(SURFSPH_OPENMP)
  target_link_libraries(surfsph_grid PUBLIC OpenMP::OpenMP_CXX)
endif()
