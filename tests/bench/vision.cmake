# Vision benchmarks (included by tests/bench/CMakeLists.txt).
episervo_add_benchmark(bench_estimator
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_estimator.cpp
  LIBS episervo_core)
episervo_add_benchmark(bench_planar
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_planar.cpp
  LIBS episervo_core)
