# Vision unit tests: random generator, camera and projection, epipole estimator, shipped scenes.
episervo_add_gtest(episervo_vision_tests
  SOURCES test_random.cpp test_camera.cpp test_epipole_estimator.cpp test_scene_visibility.cpp test_visibility.cpp
          test_planar_fundamental.cpp test_planar_estimator.cpp test_planar_reconstruction.cpp
  LIBS episervo_core)
# The fast decisions against the OpenCV reference on recorded frames of shipped scenarios.
episervo_add_gtest(episervo_decisions_tests
  SOURCES test_decisions_agreement.cpp
  LIBS episervo_io episervo_core)
