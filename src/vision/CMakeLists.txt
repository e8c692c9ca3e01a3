# Vision: camera model, projection of the scene, noise and outliers, epipole estimation.
# The estimator's pipeline and its fixed-size geometry (two_view.cpp, decisions.cpp) use Eigen only;
# OpenCV is used only inside the methods' files (estimators/: fm_8point, fm_ransac, usac,
# essential, opencv_glue) and the reference decisions (decisions_opencv.cpp).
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
  estimators/opencv_glue.cpp)
