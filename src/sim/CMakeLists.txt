target_sources(episervo_core PRIVATE scenario.cpp simulation.cpp)
