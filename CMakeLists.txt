cmake_minimum_required(VERSION 3.20)
project(surfsph VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 compiles a C probe

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -O3 without -ffast-math: results must not depend on the thread count, and NaN checks must work.
# -fno-math-errno and -fno-trapping-math let the pair loop vectorise: they allow computing both
# sides of a select (errno and FP traps are never used; no value changes, NaN checks still work).
# The pair loop is SIMD: AVX-512 (x86-64-v4: 8 doubles a vector) where the building machine
# runs it, else AVX2 + FMA (x86-64-v3), else x86-64-v2; SURFSPH_MARCH overrides. Each gives
# its own bits (the sums' lanes differ); within one build they do not depend on the threads.
include(CheckCXXSourceRuns)
set(SURFSPH_MARCH "" CACHE STRING "-march for the build (empty: x86-64-v4, v3 or v2, the best this machine runs)")
if(SURFSPH_MARCH STREQUAL "")
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx512f\") && __builtin_cpu_supports(\"avx512bw\") && __builtin_cpu_supports(\"avx512cd\") && __builtin_cpu_supports(\"avx512dq\") && __builtin_cpu_supports(\"avx512vl\") ? 0 : 1; }"
                        SURFSPH_HOST_HAS_AVX512)
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
                        SURFSPH_HOST_HAS_AVX2)
  if(SURFSPH_HOST_HAS_AVX512)
    set(SURFSPH_MARCH_RESOLVED x86-64-v4)
  elseif(SURFSPH_HOST_HAS_AVX2)
    set(SURFSPH_MARCH_RESOLVED x86-64-v3)
  else()
    set(SURFSPH_MARCH_RESOLVED x86-64-v2)
  endif()
else()
  set(SURFSPH_MARCH_RESOLVED ${SURFSPH_MARCH})
endif()
message(STATUS "surfsph: -march=${SURFSPH_MARCH_RESOLVED}")
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=${SURFSPH_MARCH_RESOLVED} -fno-math-errno -fno-trapping-math -DNDEBUG")

option(SURFSPH_OPENMP "Build with OpenMP" ON)
option(SURFSPH_TESTS "Build the tests" ON)

# Every dependency comes from Debian's packages (see README.md).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(toml11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonColor IOXML IOImage FiltersCore FiltersGeneral
             RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation RenderingContext2D
             RenderingContextOpenGL2 ChartsCore FiltersGeometry)
find_package(X11 REQUIRED)  # viz checks for a display before rendering
# serial HDF5 (pkg-config's hdf5 is the MPI build); FFTW has no CMake config
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
if(SURFSPH_OPENMP)
  find_package(OpenMP REQUIRED)
endif()

add_compile_options(-Wall -Wextra)
if(SURFSPH_MARCH_RESOLVED STREQUAL "x86-64-v4" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 flags its own AVX-512 intrinsics' _mm512_undefined_pd() where Eigen inlines them
  # (GCC bug 105593, fixed in 13): a false warning by the hundred
  add_compile_options(-Wno-maybe-uninitialized)
endif()

add_subdirectory(grid)
add_subdirectory(sph)
add_subdirectory(coupling)
add_subdirectory(analysis)
add_subdirectory(cases)
add_subdirectory(viz)
add_subdirectory(app)
add_subdirectory(bench)
add_subdirectory(program)
if(SURFSPH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
