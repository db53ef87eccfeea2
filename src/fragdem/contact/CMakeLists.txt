fragdem_module(contact contact_model.cpp material_completion.cpp pair_table.cpp restitution.cpp)
target_link_libraries(fragdem_contact PUBLIC fragdem_world)
