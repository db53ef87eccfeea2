# run/: drives a scenario end to end (build, stages, outputs, checkpoints).  A module of its
# own so that the Engine stays ignorant of files and the command-line app stays thin.
fragdem_module(run run_driver.cpp checkpoint.cpp run_units.cpp
  # fragdem sweep: parameter studies as child processes, summary.csv
  sweep.cpp sweep_plan.cpp sweep_csv.cpp
  # fragdem plot: gnuplot figures of runs and sweeps, least-squares fits
  plot.cpp plot_fit.cpp plot_gnuplot.cpp
  # fragdem breakage-model: the breakage mechanics material point (seed sec. 5.2)
  breakage_model_config.cpp breakage_model_command.cpp
  # fragdem energy: the energy estimation of seed sec. 5.3
  energy_command.cpp
  # fragdem aggregates: synthetic aggregate templates (seed sec. 6.3.3)
  aggregate_command.cpp)
target_link_libraries(fragdem_run PUBLIC fragdem_lab fragdem_io fragdem_theory)
