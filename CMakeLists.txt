cmake_minimum_required(VERSION 3.20)
project(fragdem VERSION 0.1.0 LANGUAGES CXX)

option(FRAGDEM_BUILD_TESTS "Build the test suite" ON)
option(FRAGDEM_BUILD_BENCH "Build the benchmark executables" ON)
option(FRAGDEM_OPENMP "Use OpenMP threads" ON)
option(FRAGDEM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FRAGDEM_FUZZ "Build the libFuzzer target (needs clang)" OFF)
option(FRAGDEM_NATIVE "Optimise for the build machine (-march=native)" ON)
option(FRAGDEM_WERROR "Treat compiler warnings as errors (scripts/test, CI)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(FRAGDEM_WERROR)
  add_compile_options(-Werror)
endif()
# GCC 12's own AVX-512 headers initialise a variable from itself (_mm512_undefined_pd), which
# -Wmaybe-uninitialized reports at every Eigen packet operation inlined with -march=native on
# an AVX-512 machine (GCC bug 105593): a compiler-header false positive, not a finding.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13
   AND FRAGDEM_NATIVE)
  add_compile_options(-Wno-maybe-uninitialized)
endif()
# sqrt without the errno branch: fragdem never reads errno, and NaN checks stay valid.
add_compile_options(-fno-math-errno)
if(FRAGDEM_NATIVE AND NOT FRAGDEM_FUZZ)
  add_compile_options(-march=native)
endif()
if(FRAGDEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every translation unit includes Eigen through core/vec3.hpp; parsing it (and the standard
# headers) once per target instead of once per file keeps a clean 2-core build, which CI does
# three times, within its time budget.  FRAGDEM_PCH=OFF checks that headers stand alone.
option(FRAGDEM_PCH "Precompile the common third-party headers" ON)
function(fragdem_precompile target)
  if(FRAGDEM_PCH)
    target_precompile_headers(${target} PRIVATE <Eigen/Core> <Eigen/Geometry> <vector> <string>
                              <cmath> <algorithm> <memory> <span> <fmt/format.h> ${ARGN})
  endif()
endfunction()

# A file that instantiates CGAL's templates (convex hulls, bounding boxes): it runs a few times
# per run, never per step, and CGAL compiles slowly, so it is built at -O1, uninstrumented under
# the sanitizers (third-party code that would cost minutes of a 2-core CI run), and outside the
# unity batches (its own options; CMake leaves such files out anyway).
function(fragdem_cgal_source file)
  if(FRAGDEM_SANITIZE)
    set_source_files_properties(${file} PROPERTIES COMPILE_OPTIONS "-O1;-fno-sanitize=address,undefined")
  else()
    set_source_files_properties(${file} PROPERTIES COMPILE_OPTIONS "-O1")
  endif()
  set_source_files_properties(${file} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
if(FRAGDEM_OPENMP)
  find_package(OpenMP REQUIRED)
endif()

add_subdirectory(src/fragdem)
add_subdirectory(apps/fragdem)

if(FRAGDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FRAGDEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FRAGDEM_FUZZ)
  add_subdirectory(fuzz)
endif()
