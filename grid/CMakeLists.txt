# grid: the bottom layer. The linked-cell list shared by the solver and the coupling, and
# (with the coupling issue) the background Cartesian grid and its fields.
add_library(surfsph_grid STATIC cell_list.cpp)
target_include_directories(surfsph_grid PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(surfsph_grid PUBLIC Eigen3::Eigen)
if(SURFSPH_OPENMP)
  target_link_libraries(surfsph_grid PUBLIC OpenMP::OpenMP_CXX)
endif()
