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
  target_compile_definitions(fragdem_${folder}_tests PRIVATE
    FRAGDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FRAGDEM_BINARY="$<TARGET_FILE:fragdem_cli>")
  gtest_discover_tests(fragdem_${folder}_tests PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

fragdem_test_folder(unit unit)
fragdem_test_folder(verification verification)
fragdem_test_folder(regression regression)
