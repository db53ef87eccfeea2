# Peer benchmarks (not run by ctest): see bench/README.md, bench/run_settle.sh, bench/run_block.sh
# and bench/run_crush.sh.
add_executable(fragdem_bench_settle settle_bench.cpp)
target_link_libraries(fragdem_bench_settle PRIVATE fragdem_engine CLI11::CLI11 nlohmann_json::nlohmann_json)
add_executable(fragdem_bench_block block_bench.cpp)
target_link_libraries(fragdem_bench_block PRIVATE fragdem_engine fragdem_genesis CLI11::CLI11 nlohmann_json::nlohmann_json)
if(FRAGDEM_OPENMP)
  target_link_libraries(fragdem_bench_settle PRIVATE OpenMP::OpenMP_CXX)
  target_link_libraries(fragdem_bench_block PRIVATE OpenMP::OpenMP_CXX)
endif()
set_target_properties(fragdem_bench_settle fragdem_bench_block PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
# The crush benchmark runs a whole scenario through the library (run::run_scenario).
add_executable(fragdem_bench_crush crush_bench.cpp)
target_link_libraries(fragdem_bench_crush PRIVATE fragdem CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(fragdem_bench_crush PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
# Specimen compaction (lab/compacted_assembly.hpp): wall time at a given size and thread count.
add_executable(fragdem_bench_compaction compaction_bench.cpp)
target_link_libraries(fragdem_bench_compaction PRIVATE fragdem_lab CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(fragdem_bench_compaction PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
