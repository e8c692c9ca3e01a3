# Vision: camera model, projection of the scene, noise and outliers, epipole estimation.
# OpenCV is used only inside epipole_estimator.cpp (planar_fundamental.cpp, planar_reconstruction.cpp: Eigen only).
target_sources(episervo_core PRIVATE camera.cpp epipole_estimator.cpp planar_fundamental.cpp planar_reconstruction.cpp)
