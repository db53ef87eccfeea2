# One static library per module; dependencies point one way:
# core <- world <- contact, neighbor, genesis, measure <- breakage <- engine <- io <- lab <- run
function(fragdem_module name)
  add_library(fragdem_${name} STATIC ${ARGN})
  target_include_directories(fragdem_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(fragdem_${name} PUBLIC FRAGDEM_VERSION="${PROJECT_VERSION}")
  fragdem_precompile(fragdem_${name})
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
