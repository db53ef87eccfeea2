fragdem_module(lab world_builder.cpp random_fill_generator.cpp stage.cpp bond_factory.cpp crush_lab.cpp grain_breakage.cpp oedometer_lab.cpp oedometer_report.cpp bonded_specimen.cpp concrete_aggregates.cpp concrete_lab.cpp compacted_assembly.cpp compaction_cache.cpp
  start_checks.cpp protocols.cpp oedometer_protocol.cpp concrete_protocol.cpp)
target_link_libraries(fragdem_lab PUBLIC fragdem_io fragdem_engine fragdem_genesis fragdem_measure fragdem_breakage)
