find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per folder; each TEST becomes a ctest case with the folder's label.
# unit: < 1 s each.  verification: analytic checks, < 30 s each.  regression: reference CSVs.
# slow: minutes; not run by scripts/test.
add_library(fragdem_tests_pch STATIC ${PROJECT_SOURCE_DIR}/src/fragdem/pch_stub.cpp)
target_link_libraries(fragdem_tests_pch PUBLIC fragdem GTest::gtest_main)
fragdem_precompile(fragdem_tests_pch <gtest/gtest.h> <nlohmann/json.hpp> <filesystem>)

function(fragdem_test_folder folder label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(fragdem_${folder}_tests ${sources})
  target_link_libraries(fragdem_${folder}_tests PRIVATE fragdem GTest::gtest_main)
  target_include_directories(fragdem_${folder}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # The three test executables share one precompiled header (the same flags).
  if(FRAGDEM_PCH AND TARGET fragdem_tests_pch)
    target_precompile_headers(fragdem_${folder}_tests REUSE_FROM fragdem_tests_pch)
  endif()
  target_compile_definitions(fragdem_${folder}_tests PRIVATE
    FRAGDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FRAGDEM_BINARY="$<TARGET_FILE:fragdem_cli>")
  gtest_discover_tests(fragdem_${folder}_tests PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

fragdem_test_folder(unit unit)
fragdem_test_folder(verification verification)
fragdem_test_folder(regression regression)
# slow: longer checks kept out of scripts/test (ctest -L slow runs them); none at present.
fragdem_test_folder(slow slow)

# Every example scenario validates and runs a few steps, so examples never rot (STYLE.md).
file(GLOB example_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.toml ${PROJECT_SOURCE_DIR}/examples/*/*.toml)
foreach(example ${example_files})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/examples ${example})
  string(REPLACE "/" "." name ${rel})
  add_test(NAME example.${name}.check COMMAND fragdem_cli check ${example})
  # A bonded specimen's genesis is a simulation of its own, run before the first step: even the
  # reduced chapter-6 specimens take minutes today (docs/validation/chapter6.md), so they are
  # validated only.
  file(READ ${example} example_text)
  string(FIND "${example_text}" "\"bonded_specimen\"" genesis_at)
  if(NOT genesis_at EQUAL -1)
    set_tests_properties(example.${name}.check PROPERTIES LABELS regression)
    continue()
  endif()
  add_test(NAME example.${name}.run
           COMMAND fragdem_cli run ${example} --out ${CMAKE_CURRENT_BINARY_DIR}/examples/${name}
                   --max-steps 200 --quiet --threads 1 --overwrite)
  set_tests_properties(example.${name}.check example.${name}.run PROPERTIES LABELS regression)
endforeach()
# Full-size examples (examples/*/full/) are only validated: building their specimens alone
# takes hours (docs/validation/).
file(GLOB full_examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*/full/*.toml)
foreach(example ${full_examples})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/examples ${example})
  string(REPLACE "/" "." name ${rel})
  add_test(NAME example.${name}.check COMMAND fragdem_cli check ${example})
  set_tests_properties(example.${name}.check PROPERTIES LABELS regression)
endforeach()
