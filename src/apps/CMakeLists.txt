add_executable(episervo main.cpp)
target_link_libraries(episervo PRIVATE episervo_io episervo_core CLI11::CLI11 episervo_warnings)
# The executable sits at the top of the build tree: build/episervo.
set_target_properties(episervo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
