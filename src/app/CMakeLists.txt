# The application: one file per subcommand (*_command.cpp), the run folder, progress, the worker
# pool, plots (gnuplot), run images and video, the reproduce report. main.cpp is the executable's
# (src/CMakeLists.txt).
target_sources(episervo_app PRIVATE
  exit_status.cpp interrupt.cpp version.cpp atomic_output_dir.cpp run_folder.cpp progress.cpp worker_pool.cpp text_format.cpp
  run_command.cpp
  sweep_command.cpp sweep_trial.cpp sweep_results.cpp
  merge_command.cpp
  compare_command.cpp compare_report.cpp
  reproduce_command.cpp reproduce_cases.cpp reproduce_report.cpp reproduce_index.cpp
  keys_command.cpp plot_command.cpp
  plots.cpp gnuplot.cpp
  run_images_open.cpp run_page.cpp)
target_compile_definitions(episervo_app PRIVATE
  EPISERVO_MEDIA_MODULE_DIR="${PROJECT_BINARY_DIR}"
  EPISERVO_PLOT_SCRIPT_DIR="${PROJECT_SOURCE_DIR}/src/scripts"
  EPISERVO_REPRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The version (app/version.h): the project's and the source tree's git commit, refreshed at every
# build; version_info.h is rewritten only when its text changes.
add_custom_target(episervo_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/version_info.h -P ${PROJECT_SOURCE_DIR}/src/scripts/version.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/version_info.h
  COMMENT "episervo version"
  VERBATIM)
add_dependencies(episervo_app episervo_version)

# The run page's HTML/JS/CSS (src/app/run_page.html) becomes a string of the binary: a header
# generated at configure time, regenerated when the page changes.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/run_page.html EPISERVO_RUN_PAGE_HTML)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS run_page.html)
configure_file(run_page_template.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/run_page_template.h @ONLY)
target_include_directories(episervo_app PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The media module, libepiservo_media.so next to build/episervo: the run images, composites and video
# (run_images.cpp, video_file.cpp) and the rendering feature camera of epipoles.source: images
# (feature_camera.cpp), with the render layer, OSMesa, ViSP's io and OpenCV's imgcodecs and
# videoio. openRunImageWriter() and renderedFeatureCameras() (run_images_open.cpp) load it with dlopen
# when a run has images on or takes its epipoles from images, so other runs do not load those ~220
# shared libraries (README, "Performance": start-up).
# Only its entry point is exported; the copies of the layers it links are hidden (--exclude-libs).
add_library(episervo_media MODULE run_images.cpp video_file.cpp feature_camera.cpp)
target_link_libraries(episervo_media PRIVATE episervo_app episervo_render visp_io opencv_core opencv_imgproc
                                             opencv_videoio episervo_warnings)
set_target_properties(episervo_media PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_options(episervo_media PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
