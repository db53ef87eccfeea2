fragdem_module(lab world_builder.cpp stage.cpp)
target_link_libraries(fragdem_lab PUBLIC fragdem_io fragdem_engine)
