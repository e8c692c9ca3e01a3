target_sources(episervo_core PRIVATE simulation.cpp run_summary.cpp epipole_sensor.cpp resection_handover.cpp)
target_sources(episervo_core PRIVATE scenario_validate.cpp)
target_sources(episervo_core PRIVATE random.cpp)
target_sources(episervo_core PRIVATE faults.cpp)
