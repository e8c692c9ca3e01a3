# integration tests: see integration.cmake
