# One static library per module; dependencies point one way:
# core <- world <- contact, neighbor, genesis, measure <- breakage <- engine <- io <- lab <- run
#
# Precompiled headers: one per set of compile flags, shared by the modules that have those
# flags (REUSE_FROM), instead of one per module.  A PCH is only valid for the flags it was
# built with; -fopenmp defines _OPENMP, which Eigen reads, so the OpenMP modules get their
# own, and measure/ and genesis/ (CGAL's -frounding-math) compile their own.  Building the thirteen PCHs
# cost more than they saved on a clean two-core build (.ninja_log: 40-70 s each).
set(fragdem_openmp_modules neighbor engine io lab run)
add_library(fragdem_pch_base STATIC ${CMAKE_CURRENT_SOURCE_DIR}/pch_stub.cpp)
target_link_libraries(fragdem_pch_base PUBLIC Eigen3::Eigen fmt::fmt)
target_compile_definitions(fragdem_pch_base PUBLIC FRAGDEM_VERSION="${PROJECT_VERSION}")
fragdem_precompile(fragdem_pch_base)
add_library(fragdem_pch_omp STATIC ${CMAKE_CURRENT_SOURCE_DIR}/pch_stub.cpp)
target_link_libraries(fragdem_pch_omp PUBLIC Eigen3::Eigen fmt::fmt)
target_compile_definitions(fragdem_pch_omp PUBLIC FRAGDEM_VERSION="${PROJECT_VERSION}")
if(FRAGDEM_OPENMP)
  target_link_libraries(fragdem_pch_omp PUBLIC OpenMP::OpenMP_CXX)
endif()
fragdem_precompile(fragdem_pch_omp)

function(fragdem_module name)
  add_library(fragdem_${name} STATIC ${ARGN})
  target_include_directories(fragdem_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(fragdem_${name} PUBLIC FRAGDEM_VERSION="${PROJECT_VERSION}")
  if(NOT FRAGDEM_PCH)
    return()
  elseif(name STREQUAL "measure" OR name STREQUAL "genesis")
    fragdem_precompile(fragdem_${name})
  elseif(name IN_LIST fragdem_openmp_modules AND FRAGDEM_OPENMP)
    target_precompile_headers(fragdem_${name} REUSE_FROM fragdem_pch_omp)
  else()
    target_precompile_headers(fragdem_${name} REUSE_FROM fragdem_pch_base)
  endif()
endfunction()

foreach(m core world contact neighbor genesis measure breakage engine io lab run theory)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()

add_library(fragdem INTERFACE)
target_link_libraries(fragdem INTERFACE fragdem_run)
foreach(m genesis measure breakage theory)
  if(TARGET fragdem_${m})
    target_link_libraries(fragdem INTERFACE fragdem_${m})
  endif()
endforeach()
