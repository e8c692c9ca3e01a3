target_sources(episervo_robot PRIVATE unicycle.cpp actuator_limits.cpp actuator.cpp)
