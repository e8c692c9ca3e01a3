target_sources(episervo_io PRIVATE run_writer.cpp)
