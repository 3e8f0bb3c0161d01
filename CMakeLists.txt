cmake_minimum_required(VERSION 3.25)
project(wetdem VERSION 0.1.0 LANGUAGES C CXX)   # C is needed by FindHDF5 COMPONENTS C

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
# -march=native (default): the code is compiled for the vector units of the machine that builds it
# (as GROMACS's GMX_SIMD=AUTO does); the contact loop then runs 4 or 8 contacts per instruction
# (AVX2 / AVX-512) instead of 2 (SSE2). The bits are the same either way (no FMA contraction, the
# vector operations are the IEEE ones); switch it OFF for binaries that must run on another CPU.
option(WETDEM_NATIVE "compile with -march=native (binaries run only on CPUs like the build machine's)" ON)
# -mavx2: three-operand SSE/AVX code, fewer register moves in the pair loop (dry drum: -17 %
# instructions per step); the same bits as the default build (no FMA: -ffp-contract=off).
option(WETDEM_AVX2 "compile with -mavx2 (binaries need an AVX2 CPU)" OFF)
option(WETDEM_SANITIZE "address + undefined behaviour sanitizers" OFF)

set(MPI_CXX_SKIP_MPICXX ON CACHE BOOL "" FORCE)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "serial HDF5 found (${HDF5_INCLUDE_DIRS}); install libhdf5-openmpi-dev")
endif()
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
add_library(METIS::METIS UNKNOWN IMPORTED)
set_target_properties(METIS::METIS PROPERTIES IMPORTED_LOCATION "${METIS_LIBRARY}"
                      INTERFACE_INCLUDE_DIRECTORIES "${METIS_INCLUDE_DIR}")
find_package(toml11 3 REQUIRED)
find_package(CLI11 2 REQUIRED)

# Common flags. -ffp-contract=off: no fused multiply-add contraction, so one expression gives
# the same bits wherever it is inlined (decomposition invariance, issue #7). -fno-math-errno:
# sqrt is one instruction, not a library call (same bits: sqrt is correctly rounded either way).
# -fno-trapping-math: no code relies on floating-point traps, so the branch-free contact law
# (both outcomes of a choice computed, one selected) may be vectorised; it changes no result.
add_library(wetdem_flags INTERFACE)
target_compile_options(wetdem_flags INTERFACE -Wall -Wextra -Wpedantic -ffp-contract=off -fno-math-errno
                       -fno-trapping-math
                       $<$<BOOL:${WETDEM_NATIVE}>:-march=native> $<$<BOOL:${WETDEM_AVX2}>:-mavx2>)
target_include_directories(wetdem_flags INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
# Precompiled Eigen headers: core/vec3.hpp brings <Eigen/Core> and <Eigen/Geometry> into every
# source file, and parsing them took about 2 s of each file's compile time (of ~3-6 s), in the
# Release and the sanitizer build alike. Each target that links wetdem_flags compiles them once
# and every one of its files starts from that image. The object code is the same with or
# without (scripts/same_bits gives the same bits); OFF builds the plain way.
option(WETDEM_PCH "precompile the Eigen headers (and Catch2's in the tests)" ON)
target_link_libraries(wetdem_flags INTERFACE Eigen3::Eigen)
if(WETDEM_PCH)
  target_precompile_headers(wetdem_flags INTERFACE <Eigen/Core> <Eigen/Geometry>)
endif()
# -fno-sanitize-recover=all: the first UBSan report aborts the process (by default UBSan prints
# "runtime error:" and carries on), so any report fails the test that triggered it (scripts/sanitize).
if(WETDEM_SANITIZE)
  target_compile_options(wetdem_flags INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all
                         -fno-omit-frame-pointer)
  target_link_options(wetdem_flags INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

# One library per layer; the link graph enforces the direction core <- physics, core <- parallel <- io.
file(GLOB core_sources CONFIGURE_DEPENDS core/*.cpp)
# Provenance (core/build_info.hpp): the version and git commit, regenerated at every build.
set(build_info_source ${CMAKE_BINARY_DIR}/generated/build_info.cpp)
add_custom_target(wetdem_build_info ALL
                  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${build_info_source}
                          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/build_info.cmake
                  BYPRODUCTS ${build_info_source} VERBATIM)
add_library(wetdem_core STATIC ${core_sources} ${build_info_source})
add_dependencies(wetdem_core wetdem_build_info)
target_link_libraries(wetdem_core PUBLIC Eigen3::Eigen wetdem_flags)

file(GLOB physics_sources CONFIGURE_DEPENDS physics/*.cpp)
add_library(wetdem_physics STATIC ${physics_sources})
target_link_libraries(wetdem_physics PUBLIC wetdem_core)

file(GLOB parallel_sources CONFIGURE_DEPENDS parallel/*.cpp)
add_library(wetdem_parallel STATIC ${parallel_sources})
target_link_libraries(wetdem_parallel PUBLIC wetdem_core MPI::MPI_CXX METIS::METIS)

file(GLOB io_sources CONFIGURE_DEPENDS io/*.cpp)
add_library(wetdem_io STATIC ${io_sources})
target_link_libraries(wetdem_io PUBLIC wetdem_core wetdem_parallel HDF5::HDF5 toml11::toml11 CLI11::CLI11)

file(GLOB driver_sources CONFIGURE_DEPENDS drivers/*.cpp)
list(FILTER driver_sources EXCLUDE REGEX ".*/main\\.cpp$")
add_library(wetdem_drivers STATIC ${driver_sources})
target_link_libraries(wetdem_drivers PUBLIC wetdem_physics wetdem_parallel wetdem_io)

add_executable(wetdem drivers/main.cpp)
target_link_libraries(wetdem PRIVATE wetdem_drivers)

# wetdem_angle: wetdem's angle-of-repose routine applied to particle frames (other codes' dumps,
# wetdem's snapshots) for the cross-code comparison of validation/peers/.
add_executable(wetdem_angle tools/wetdem_angle.cpp)
target_link_libraries(wetdem_angle PRIVATE wetdem_physics CLI11::CLI11)

enable_testing()
add_subdirectory(tests)
