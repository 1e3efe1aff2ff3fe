# tests: GoogleTest, run by CTest. Numbers are asserted against analytic results,
# conservation laws and the measured data in ../shared/data.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(surfsph_testing STATIC testing.cpp)
target_link_libraries(surfsph_testing PUBLIC surfsph_app GTest::gtest)
target_compile_definitions(surfsph_testing PUBLIC
  SURFSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SURFSPH_BINARY="$<TARGET_FILE:surfsph>"
  SURFSPH_BUILD_DIR="${PROJECT_BINARY_DIR}")

foreach(t kernels cell_list eos conservation boundary cases cli series_file grid projector coupling waves overturn wavemaker absorption restart fuzz turbulence dissipation threads reflection irregular density_diffusion
        docs_commands)
  add_executable(test_${t} test_${t}.cpp)
  target_link_libraries(test_${t} PRIVATE surfsph_testing GTest::gtest_main)
  set(props TIMEOUT 600)
  if(t STREQUAL "restart")  # its tests share one reference run's folder (reference_run): one at a time under ctest -j
    list(APPEND props RESOURCE_LOCK restart_reference)
  endif()
  gtest_discover_tests(test_${t} DISCOVERY_TIMEOUT 60 PROPERTIES ${props})
endforeach()
add_dependencies(test_cli surfsph)
add_dependencies(test_restart surfsph)
add_dependencies(test_docs_commands surfsph)
target_link_libraries(test_fuzz PRIVATE surfsph_fuzz)
target_link_libraries(test_dissipation PRIVATE surfsph_bench)
add_dependencies(test_fuzz surfsph)

# tests that render PNGs: their main() re-runs itself under xvfb-run where there is no display
foreach(t plot render waves_png bench paraview)
  add_executable(test_${t} test_${t}.cpp render_main.cpp)
  target_link_libraries(test_${t} PRIVATE surfsph_testing GTest::gtest)
  gtest_discover_tests(test_${t} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
add_dependencies(test_bench surfsph)
add_dependencies(test_paraview surfsph)
