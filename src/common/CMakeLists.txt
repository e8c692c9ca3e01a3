target_sources(episervo_common PRIVATE random.cpp config_error.cpp)
