target_sources(episervo_robot PRIVATE unicycle.cpp actuator.cpp)
