# ctest label of every test in this directory and below (ctest -L integration; src/scripts/ci-sanitize.sh).
# tests/integration: the closed loop and the episervo binary (CLI, sweeps, plots, bad inputs, fuzz regressions)
set_property(DIRECTORY PROPERTY LABELS integration)

episervo_add_gtest(episervo_closed_loop_tests
  SOURCES test_closed_loop.cpp
  LIBS episervo_core)
episervo_add_gtest(episervo_cli_tests
  SOURCES test_cli.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(episervo_cli_tests episervo)
# episervo sweep / merge (issue 6): shards, jobs, resume, bad sweep files, the 200-pose sweep.
episervo_add_gtest(episervo_sweep_tests
  SOURCES test_sweep.cpp
  LIBS episervo_app nlohmann_json::nlohmann_json)
add_dependencies(episervo_sweep_tests episervo)
# episervo compare (issue 18): a tiny comparison end to end, bad comparison files.
episervo_add_gtest(episervo_compare_tests
  SOURCES test_compare.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(episervo_compare_tests episervo)
episervo_add_gtest(episervo_plot_tests
  SOURCES test_plots.cpp
  LIBS episervo_app)
add_dependencies(episervo_plot_tests episervo)
# Bad input at the command line (tests/data/bad/, tests/data/bad_set.txt), and the fuzz
# regressions and seed corpora of tests/fuzz/ replayed through the same checks as the fuzzers.
episervo_add_gtest(episervo_bad_inputs_tests
  SOURCES test_bad_inputs.cpp
          ${PROJECT_SOURCE_DIR}/tests/fuzz/test_fuzz_regressions.cpp
          ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_harness.cpp
  LIBS episervo_io)
add_dependencies(episervo_bad_inputs_tests episervo)
# Output folders (the ownership rule, names, atomic replacement) and interrupts (SIGINT, SIGTERM).
episervo_add_gtest(episervo_atomic_output_tests
  SOURCES test_atomic_output.cpp
  LIBS episervo_app nlohmann_json::nlohmann_json)
add_dependencies(episervo_atomic_output_tests episervo)
episervo_add_gtest(episervo_estimated_loop_tests
  SOURCES test_estimated_loop.cpp
  LIBS episervo_io episervo_core)
# Fault injection in the loop (faults.*): each fault kind, the Fig. 2 cases with faults.
episervo_add_gtest(episervo_faults_loop_tests
  SOURCES test_faults_loop.cpp
  LIBS episervo_io episervo_core nlohmann_json::nlohmann_json)
# episervo reproduce --quick: every run of Section VI, the figures and report.md.
episervo_add_gtest(episervo_reproduce_tests
  SOURCES test_reproduce.cpp
  LIBS episervo_app nlohmann_json::nlohmann_json opencv_core opencv_imgcodecs)
add_dependencies(episervo_reproduce_tests episervo)
# Depth correction, step 2 (issue 8): analytic poses, the unobservable start, estimated with noise.
episervo_add_gtest(episervo_depth_tests
  SOURCES test_depth_correction.cpp
  LIBS episervo_io episervo_core)
# Smooth switching and the drive (issue 13): the default controller's bounds, the small robot,
# estimated epipoles, a quarter of the 200-pose sweep at 1/30 s.
episervo_add_gtest(episervo_smooth_loop_tests
  SOURCES test_smooth_loop.cpp
  LIBS episervo_io episervo_core nlohmann_json::nlohmann_json)
add_dependencies(episervo_smooth_loop_tests episervo)
# Keeping the scene in view (issue 14): visibility reporting, the FOV-aware servo on the room scene.
episervo_add_gtest(episervo_fov_loop_tests
  SOURCES test_fov_loop.cpp
  LIBS episervo_app episervo_io episervo_core)
# The PBVS baseline (issue 18) in closed loop on the Fig. 2 starts, analytic epipoles.
episervo_add_gtest(episervo_pbvs_loop_tests
  SOURCES test_pbvs_loop.cpp
  LIBS episervo_io episervo_core)
# The image-based baselines (issue 18: ibvs, two_step) in closed loop on the room scene, analytic epipoles.
episervo_add_gtest(episervo_baselines_loop_tests
  SOURCES test_baselines_loop.cpp
  LIBS episervo_io episervo_core)
# epipoles.source: images through the executable (OSMesa, OpenCV features2d): a short run.
episervo_add_gtest(episervo_images_loop_tests
  SOURCES test_images_loop.cpp
  LIBS episervo_io nlohmann_json::nlohmann_json)
add_dependencies(episervo_images_loop_tests episervo)
