# The drone's build needs OpenCV's core, imgproc and dnn only. Debian's libopencv-core-dev, -imgproc-dev and
# -dnn-dev carry no CMake config (libopencv-dev does, with some 300 packages more for arm64), so the three libraries
# are imported from where Debian puts them, under the targets OpenCV's config would define.
find_path(SWOOP_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_path(SWOOP_OPENCV_ARCH_INCLUDE_DIR opencv2/cvconfig.h
          PATHS /usr/include/${CMAKE_LIBRARY_ARCHITECTURE}/opencv4 NO_DEFAULT_PATH REQUIRED)
foreach(module core imgproc dnn)
  find_library(SWOOP_OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
  add_library(opencv_${module} UNKNOWN IMPORTED)
  set_target_properties(opencv_${module} PROPERTIES IMPORTED_LOCATION ${SWOOP_OPENCV_${module}_LIBRARY}
                        INTERFACE_INCLUDE_DIRECTORIES "${SWOOP_OPENCV_INCLUDE_DIR};${SWOOP_OPENCV_ARCH_INCLUDE_DIR}")
endforeach()
