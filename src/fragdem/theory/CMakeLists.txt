fragdem_module(theory psd_law.cpp comminution_surface.cpp)
target_link_libraries(fragdem_theory PUBLIC fragdem_core)
