# ONNX Runtime's C and C++ API headers, from an installation laid out like the official release archive
# (include/, lib/): $ONNXRUNTIME_ROOT or -DONNXRUNTIME_ROOT, else where scripts/setup.sh puts it. swoop loads the
# library itself when a network first needs it (inference/onnxruntime_network.cpp), so only the headers are needed
# to build; without them every network runs on OpenCV DNN, and CMake says so.
set(SWOOP_ONNXRUNTIME_VERSION 1.30.0)
if(DEFINED ENV{ONNXRUNTIME_ROOT} AND NOT ONNXRUNTIME_ROOT)
  set(ONNXRUNTIME_ROOT "$ENV{ONNXRUNTIME_ROOT}")
endif()
set(ONNXRUNTIME_ROOT "/opt/swoop/onnxruntime-${SWOOP_ONNXRUNTIME_VERSION}" CACHE PATH "ONNX Runtime installation")
option(SWOOP_ONNXRUNTIME "Build the ONNX Runtime engine when its headers are found" ON)

set(SWOOP_HAVE_ONNXRUNTIME OFF)
if(SWOOP_ONNXRUNTIME)
  find_path(ONNXRUNTIME_INCLUDE_DIR onnxruntime_cxx_api.h
            PATHS "${ONNXRUNTIME_ROOT}/include" "${ONNXRUNTIME_ROOT}/include/onnxruntime" NO_DEFAULT_PATH)
  if(ONNXRUNTIME_INCLUDE_DIR)
    set(SWOOP_HAVE_ONNXRUNTIME ON)
    # Where the running program looks: -DSWOOP_ONNXRUNTIME_LIBRARY (a cross build names the drone's path), else
    # the installation's; $SWOOP_ONNXRUNTIME_LIBRARY overrides either at run time.
    if(NOT SWOOP_ONNXRUNTIME_LIBRARY)
      set(SWOOP_ONNXRUNTIME_LIBRARY "${ONNXRUNTIME_ROOT}/lib/libonnxruntime.so.1")
    endif()
    message(STATUS "ONNX Runtime: headers in ${ONNXRUNTIME_INCLUDE_DIR}, library loaded from ${SWOOP_ONNXRUNTIME_LIBRARY}")
  endif()
endif()
if(NOT SWOOP_HAVE_ONNXRUNTIME)
  message(STATUS "ONNX Runtime: not found in ${ONNXRUNTIME_ROOT} (scripts/setup.sh installs it): networks run on OpenCV DNN")
endif()
