# viz: VTK XML output for ParaView (and, with later issues, off-screen images and plots).
add_library(surfsph_viz STATIC pvd_collection.cpp particle_vtu.cpp grid_vti.cpp)
target_link_libraries(surfsph_viz PUBLIC surfsph_sph surfsph_grid PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
