# libFuzzer target for the scenario reader (FRAGDEM_FUZZ=ON, clang only; run scripts/fuzz).
# It compiles the sources it needs itself, with the fuzzer and sanitizers, because the main
# libraries are built without them; toml++ (toml_implementation.cpp) and fmt (header-only) too.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FRAGDEM_FUZZ needs clang: configure with CXX=clang++")
endif()

set(fragdem_src ${CMAKE_CURRENT_SOURCE_DIR}/../src)
set(io ${fragdem_src}/fragdem/io)
file(GLOB lab_test_sources CONFIGURE_DEPENDS ${io}/lab_tests/*.cpp)
add_executable(fuzz_scenario_reader
  fuzz_scenario_reader.cpp
  toml_implementation.cpp
  ${fragdem_src}/fragdem/core/error.cpp
  ${fragdem_src}/fragdem/core/units.cpp
  ${fragdem_src}/fragdem/core/interval.cpp
  # the material keys are the contact sub-models' declarations
  ${fragdem_src}/fragdem/contact/contact_model.cpp
  ${fragdem_src}/fragdem/contact/pair_table.cpp
  ${fragdem_src}/fragdem/contact/restitution.cpp
  ${io}/scenario_reader.cpp
  ${io}/scenario_keys.cpp
  ${io}/scenario_json.cpp
  ${io}/scenario_overrides.cpp
  ${io}/table_reader.cpp
  ${io}/unknown_keys.cpp
  ${io}/near_miss.cpp
  ${io}/read_materials.cpp
  ${io}/read_bodies.cpp
  ${io}/read_walls.cpp
  ${io}/read_stages.cpp
  ${io}/read_bonds.cpp
  ${io}/lab_catalogue.cpp
  ${lab_test_sources}
  ${io}/read_breakage.cpp
  ${io}/read_random_fill.cpp
  ${io}/read_bonded_specimen.cpp
  ${fragdem_src}/fragdem/genesis/size_distribution.cpp
  ${fragdem_src}/fragdem/genesis/random_fill.cpp
  ${fragdem_src}/fragdem/genesis/grading_curve.cpp
  ${io}/particle_checks.cpp
  ${io}/toml_precheck.cpp
)
target_include_directories(fuzz_scenario_reader PRIVATE ${fragdem_src})
target_compile_definitions(fuzz_scenario_reader PRIVATE TOML_HEADER_ONLY=0)
set_source_files_properties(toml_implementation.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=unreachable)
# Its TOML_IMPLEMENTATION must not reach the other sources of a unity batch.
set_source_files_properties(toml_implementation.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_compile_options(fuzz_scenario_reader PRIVATE ${fuzz_flags} -gline-tables-only -O1)
target_link_options(fuzz_scenario_reader PRIVATE ${fuzz_flags})
target_link_libraries(fuzz_scenario_reader PRIVATE Eigen3::Eigen fmt::fmt-header-only nlohmann_json::nlohmann_json)
