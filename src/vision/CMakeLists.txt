# Vision: camera model, projection of the scene, noise and outliers, epipole estimation.
# OpenCV is used only inside epipole_estimator.cpp.
target_sources(episervo_vision PRIVATE camera.cpp epipole_estimator.cpp estimator_options.cpp)
