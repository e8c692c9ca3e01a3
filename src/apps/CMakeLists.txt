add_executable(episervo main.cpp)
target_link_libraries(episervo PRIVATE episervo_io episervo_core CLI11::CLI11 episervo_warnings)
