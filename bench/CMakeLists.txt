# Peer benchmarks (not run by ctest): see bench/README.md and bench/run_settle.sh.
add_executable(fragdem_bench_settle settle_bench.cpp)
target_link_libraries(fragdem_bench_settle PRIVATE fragdem_engine CLI11::CLI11 nlohmann_json::nlohmann_json)
if(FRAGDEM_OPENMP)
  target_link_libraries(fragdem_bench_settle PRIVATE OpenMP::OpenMP_CXX)
endif()
set_target_properties(fragdem_bench_settle PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
