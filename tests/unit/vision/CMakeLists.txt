# Vision unit tests: camera and projection, epipole estimators, shipped scenes; and sim/visibility
# (../sim/test_visibility.cpp), which uses this folder's scene fixtures.
episervo_add_gtest(episervo_vision_tests
  SOURCES test_camera.cpp test_epipole_estimator.cpp test_scene_visibility.cpp ../sim/test_visibility.cpp
          test_planar_fundamental.cpp test_planar_estimator.cpp test_planar_reconstruction.cpp test_two_view.cpp
  LIBS episervo_core)
# test_two_view.cpp tests the vision library's internal fixed-size algebra (src/vision/two_view.h).
target_include_directories(episervo_vision_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src/vision)
# The fast decisions against the OpenCV reference on recorded frames of shipped scenarios.
episervo_add_gtest(episervo_decisions_tests
  SOURCES test_decisions_agreement.cpp
  LIBS episervo_io episervo_core)
