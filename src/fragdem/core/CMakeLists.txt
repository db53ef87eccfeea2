fragdem_module(core error.cpp interval.cpp units.cpp)
target_link_libraries(fragdem_core PUBLIC Eigen3::Eigen fmt::fmt)
