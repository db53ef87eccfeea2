fragdem_module(contact pair_table.cpp restitution.cpp)
target_link_libraries(fragdem_contact PUBLIC fragdem_world)
