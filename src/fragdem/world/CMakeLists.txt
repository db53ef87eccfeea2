fragdem_module(world particle_store.cpp bond_store.cpp wall.cpp world.cpp)
target_link_libraries(fragdem_world PUBLIC fragdem_core)
