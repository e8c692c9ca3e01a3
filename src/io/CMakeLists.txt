target_sources(episervo_io PRIVATE run_writer.cpp run_command.cpp)
target_sources(episervo_io PRIVATE yaml_strict.cpp scenario_yaml.cpp scene_yaml.cpp)
