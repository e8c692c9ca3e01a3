# Strict YAML layer: scenario and scene loaders, validate(), fixtures in tests/data/{good,bad}.
episervo_add_gtest(episervo_io_tests
  SOURCES test_yaml_strict.cpp test_scenario_yaml.cpp test_scene_yaml.cpp test_compare_yaml.cpp
  LIBS episervo_io)
