# bench: `surfsph-bench`, the performance and validation benchmarks (dam break against
# Lobovsky et al. 2014, cost of the optional terms, still tank, cost of the coupling). Writes no files.
add_executable(surfsph-bench bench_main.cpp common.cpp dambreak.cpp terms.cpp still_tank.cpp coupling.cpp)
target_link_libraries(surfsph-bench PRIVATE surfsph_app CLI11::CLI11)
# The default case and reference files are found relative to the source tree as well as
# the current directory, so the program runs from any build folder.
target_compile_definitions(surfsph-bench PRIVATE SURFSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
