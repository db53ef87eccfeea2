fragdem_module(genesis hcp_cluster.cpp flaws.cpp touching_pairs.cpp)
target_link_libraries(fragdem_genesis PUBLIC fragdem_core)
