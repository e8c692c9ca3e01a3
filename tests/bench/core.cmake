# Core benchmarks (included by tests/bench/CMakeLists.txt): the control step, the analytic
# epipoles, the integrator (episervo_bench_core), and whole runs with and without full logging,
# reported as a real-time factor (episervo_bench_run).
episervo_add_benchmark(episervo_bench_core
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_core.cpp
  LIBS episervo_core)
episervo_add_benchmark(episervo_bench_run
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_run.cpp
  LIBS episervo_app)
