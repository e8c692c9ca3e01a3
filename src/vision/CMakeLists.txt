# Vision: camera model, projection of the scene, noise and outliers, epipole estimation.
# The estimator's pipeline and its fixed-size geometry (two_view.cpp, decisions.cpp) use Eigen only;
# OpenCV is used only inside the methods' files (estimators/: fm_8point, fm_ransac, usac,
# essential, opencv_glue) and the reference decisions (decisions_opencv.cpp). The planar-motion F
# (planar_fundamental.cpp, estimators/planar.cpp) and the planar reconstruction and resection
# (planar_reconstruction.cpp) use Eigen only.
target_sources(episervo_vision PRIVATE
  camera.cpp
  epipole_estimator.cpp
  estimator_options.cpp
  two_view.cpp
  decisions.cpp
  decisions_opencv.cpp
  estimators/model_estimator.cpp
  estimators/registry.cpp
  estimators/fm_8point.cpp
  estimators/fm_ransac.cpp
  estimators/usac.cpp
  estimators/essential.cpp
  estimators/planar.cpp
  planar_fundamental.cpp
  planar_reconstruction.cpp
  scene_refinement.cpp
  estimators/opencv_glue.cpp
  features.cpp)
# The estimator's internal headers (two_view.h, decisions.h, estimators/*.h) by their bare names: the layer
# check (src/scripts/check-layers.py) refuses quoted includes that reach into another folder.
target_include_directories(episervo_vision PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/estimators)
