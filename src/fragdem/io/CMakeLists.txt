file(GLOB lab_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lab_tests/*.cpp)
fragdem_module(io
  scenario_reader.cpp
  scenario_keys.cpp
  scenario_json.cpp
  scenario_overrides.cpp
  table_reader.cpp
  unknown_keys.cpp
  near_miss.cpp
  read_materials.cpp
  read_bodies.cpp
  read_random_fill.cpp
  read_bonded_specimen.cpp
  crack_vtk.cpp
  read_walls.cpp
  read_stages.cpp
  read_bonds.cpp
  read_breakage.cpp
  # the laboratory tests: each declares its [lab] keys in lab_tests/ (lab_tests.hpp lists them)
  lab_catalogue.cpp ${lab_test_sources}
  csv_table.cpp
  particle_checks.cpp
  toml_precheck.cpp
  # writers
  atomic_file.cpp
  json_file.cpp
  number_format.cpp
  csv_writer.cpp
  history_columns.cpp
  wall_mesh.cpp
  vtk_writer.cpp
  pvd_series.cpp
  progress.cpp
  # aggregate templates: point clouds (.xyz, .ply, .stl) and PLY meshes
  point_cloud_reader.cpp ply_reader.cpp stl_reader.cpp aggregate_library.cpp
)
target_link_libraries(fragdem_io PUBLIC fragdem_world PkgConfig::TOMLPP nlohmann_json::nlohmann_json fmt::fmt)
# The random_fill generator keeps its region and size distribution as genesis types.
target_link_libraries(fragdem_io PUBLIC fragdem_genesis)
# The history writer reads the engine's ledger and diagnostics.
target_link_libraries(fragdem_io PUBLIC fragdem_engine)
