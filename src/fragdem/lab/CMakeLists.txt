# lab/: specimen building (world_builder, compaction, bonded specimens, in-run breakage, stages)
# and, in protocols/, the laboratory tests behind lab::Protocol, one or two files per test
# (a new test's files are picked up without a change here).
file(GLOB lab_protocol_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/protocols/*.cpp)
fragdem_module(lab world_builder.cpp random_fill_generator.cpp stage.cpp bond_factory.cpp
  grain_breakage.cpp bonded_specimen.cpp concrete_aggregates.cpp compacted_assembly.cpp
  compaction_cache.cpp start_checks.cpp ${lab_protocol_sources})
target_link_libraries(fragdem_lab PUBLIC fragdem_io fragdem_engine fragdem_genesis fragdem_measure fragdem_breakage)
