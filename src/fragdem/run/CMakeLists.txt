# run/: drives a scenario end to end (build, stages, outputs, checkpoints).  A module of its
# own so that the Engine stays ignorant of files and the command-line app stays thin.
fragdem_module(run run_driver.cpp checkpoint.cpp run_units.cpp
  # fragdem sweep: parameter studies as child processes, summary.csv
  sweep.cpp sweep_plan.cpp sweep_csv.cpp
  # fragdem plot: gnuplot figures of runs and sweeps, least-squares fits
  plot.cpp plot_fit.cpp plot_gnuplot.cpp)
target_link_libraries(fragdem_run PUBLIC fragdem_lab fragdem_io)
