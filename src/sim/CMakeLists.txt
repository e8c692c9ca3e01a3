target_sources(episervo_sim PRIVATE simulation.cpp run_summary.cpp epipole_sensor.cpp resection_handover.cpp scenario_validate.cpp faults.cpp controllers.cpp measurement_source.cpp analytic_source.cpp
                                    epipole_filter.cpp
                                    visibility.cpp)
