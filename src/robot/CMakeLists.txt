target_sources(episervo_core PRIVATE unicycle.cpp actuator.cpp)
