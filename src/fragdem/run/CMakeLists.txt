# run/: drives a scenario end to end (build, stages, outputs, checkpoints).  A module of its
# own so that the Engine stays ignorant of files and the command-line app stays thin.
set(build_commit_cpp ${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp)
# The commit is read at every build, not at configure time, so that a binary never reports
# the commit of an older tree.
add_custom_target(fragdem_build_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${build_commit_cpp}
          -P ${PROJECT_SOURCE_DIR}/cmake/build_commit.cmake
  BYPRODUCTS ${build_commit_cpp}
  COMMENT "Reading the source tree's git commit")
set_source_files_properties(${build_commit_cpp} PROPERTIES GENERATED ON SKIP_UNITY_BUILD_INCLUSION ON
                            SKIP_PRECOMPILE_HEADERS ON)
fragdem_module(run run_driver.cpp checkpoint.cpp run_units.cpp
  # the output directory's rules (refusal, manifest, --overwrite) and a run's provenance
  run_directory.cpp provenance.cpp resume_changes.cpp ${build_commit_cpp}
  # fragdem sweep: parameter studies as child processes, summary.csv
  sweep.cpp sweep_plan.cpp sweep_csv.cpp
  # fragdem plot: gnuplot figures of runs and sweeps, least-squares fits
  plot.cpp plot_fit.cpp plot_gnuplot.cpp plot_lab.cpp plot_quantities.cpp plot_render.cpp
  # fragdem breakage-model: the breakage mechanics material point (seed sec. 5.2)
  breakage_model_config.cpp breakage_model_command.cpp
  # fragdem energy: the energy estimation of seed sec. 5.3
  energy_command.cpp
  # fragdem aggregates: synthetic aggregate templates (seed sec. 6.3.3)
  aggregate_command.cpp)
add_dependencies(fragdem_run fragdem_build_commit)
target_link_libraries(fragdem_run PUBLIC fragdem_lab fragdem_io fragdem_theory)
