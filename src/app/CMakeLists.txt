# The application: one file per subcommand (*_command.cpp), the run folder, progress, the worker
# pool, plots (gnuplot), run images and video, the reproduce report. main.cpp is the executable's
# (src/CMakeLists.txt).
target_sources(episervo_app PRIVATE
  exit_status.cpp atomic_output_dir.cpp run_folder.cpp progress.cpp worker_pool.cpp text_format.cpp
  run_command.cpp
  sweep_command.cpp sweep_trial.cpp sweep_results.cpp
  merge_command.cpp
  reproduce_command.cpp reproduce_cases.cpp reproduce_report.cpp
  keys_command.cpp
  plots.cpp gnuplot.cpp
  run_images.cpp)
target_compile_definitions(episervo_app PRIVATE
  EPISERVO_PLOT_SCRIPT_DIR="${PROJECT_SOURCE_DIR}/src/scripts"
  EPISERVO_REPRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
