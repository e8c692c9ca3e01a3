# Allocation test: its own binary, because it replaces the global operator new/delete (and
# interposes malloc) to count the allocations of the control step and of the loop.
episervo_add_gtest(episervo_alloc_tests
  SOURCES test_alloc.cpp
  LIBS episervo_io episervo_core)
# Export the executable's symbols so that the stack of an unexpected allocation has names.
target_link_options(episervo_alloc_tests PRIVATE -rdynamic)
