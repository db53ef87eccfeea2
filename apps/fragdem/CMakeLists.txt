add_executable(fragdem_cli main.cpp)
set_target_properties(fragdem_cli PROPERTIES OUTPUT_NAME fragdem RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(fragdem_cli PRIVATE fragdem CLI11::CLI11)
