# Vision unit tests: random generator, camera and projection, epipole estimator, shipped scenes.
episervo_add_gtest(episervo_vision_tests
  SOURCES test_random.cpp test_camera.cpp test_epipole_estimator.cpp test_scene_visibility.cpp test_planar_fundamental.cpp test_planar_estimator.cpp
          test_planar_reconstruction.cpp
  LIBS episervo_core)
