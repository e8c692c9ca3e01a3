episervo_add_gtest(episervo_closed_loop_tests
  SOURCES test_closed_loop.cpp
  LIBS episervo_core)
episervo_add_gtest(episervo_cli_tests
  SOURCES test_cli.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(episervo_cli_tests episervo)
