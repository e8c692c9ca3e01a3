# File formats only: strict YAML (scenarios, scenes, sweeps), log.csv, summary.json, CSV, text files.
target_sources(episervo_io PRIVATE yaml_strict.cpp scenario_yaml.cpp scene_yaml.cpp sweep_yaml.cpp compare_yaml.cpp
  log_csv.cpp summary_json.cpp csv.cpp files.cpp)
