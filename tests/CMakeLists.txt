find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per folder; each TEST becomes a ctest case with the folder's label.
# unit: < 1 s each.  verification: analytic checks, < 30 s each.  regression: reference CSVs.
function(fragdem_test_folder folder label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(fragdem_${folder}_tests ${sources})
  target_link_libraries(fragdem_${folder}_tests PRIVATE fragdem GTest::gtest_main)
  target_include_directories(fragdem_${folder}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  fragdem_precompile(fragdem_${folder}_tests <gtest/gtest.h> <nlohmann/json.hpp> <filesystem>)
  target_compile_definitions(fragdem_${folder}_tests PRIVATE
    FRAGDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FRAGDEM_BINARY="$<TARGET_FILE:fragdem_cli>")
  gtest_discover_tests(fragdem_${folder}_tests PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

fragdem_test_folder(unit unit)
fragdem_test_folder(verification verification)
fragdem_test_folder(regression regression)

# Every example scenario validates and runs a few steps, so examples never rot (STYLE.md).
file(GLOB example_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.toml ${PROJECT_SOURCE_DIR}/examples/*/*.toml)
foreach(example ${example_files})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/examples ${example})
  string(REPLACE "/" "." name ${rel})
  add_test(NAME example.${name}.check COMMAND fragdem_cli check ${example})
  add_test(NAME example.${name}.run
           COMMAND fragdem_cli run ${example} --out ${CMAKE_CURRENT_BINARY_DIR}/examples/${name}
                   --max-steps 200 --quiet --threads 1)
  set_tests_properties(example.${name}.check example.${name}.run PROPERTIES LABELS regression)
endforeach()
