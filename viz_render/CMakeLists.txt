# Headless figures with OpenCV (core, imgproc: no display, no GUI module), written as PNG
# through libpng (png_writer.h; OpenCV's imgcodecs would load GDAL into every program).
# Debian's split OpenCV packages ship no CMake config, so the libraries are found here;
# the tests read figures back with imgcodecs (OPENCV_IMGCODECS_LIBRARY).
find_package(PNG REQUIRED)
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_library(OPENCV_IMGCODECS_LIBRARY opencv_imgcodecs REQUIRED)
set(OPENCV_IMGCODECS_LIBRARY ${OPENCV_IMGCODECS_LIBRARY} PARENT_SCOPE)
foreach(module core imgproc)
  find_library(OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
  list(APPEND OPENCV_RENDER_LIBRARIES ${OPENCV_${module}_LIBRARY})
endforeach()

add_library(skyroute_render canvas.cc map_figure.cc curve_figure.cc front_figure.cc
  link_profile_figure.cc
  png_writer.cc profile_figure.cc render.cc series_figure.cc matrix_figure.cc)
target_include_directories(skyroute_render SYSTEM PUBLIC ${OPENCV_INCLUDE_DIR})
target_link_libraries(skyroute_render PUBLIC skyroute_common ${OPENCV_RENDER_LIBRARIES}
                      PRIVATE PNG::PNG)
skyroute_module_ready(skyroute_render)
