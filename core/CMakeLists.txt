# vlpg_core: the method as a pure library (Eigen, OpenCV, NLopt, zlib, the standard library only).
# zlib (zlib1g-dev) reads CLIP's gzip-compressed BPE merges list.
# xxhash.h (libxxhash-dev, used header-only) hashes the CLIP weights file for the encoder id.
find_package(ZLIB REQUIRED)
file(GLOB_RECURSE VLPG_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(vlpg_core STATIC ${VLPG_CORE_SOURCES})
target_include_directories(vlpg_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vlpg_core
  PUBLIC Eigen3::Eigen opencv_core opencv_imgproc opencv_imgcodecs vlpg_nlopt_cxx
  PRIVATE vlpg_warnings ZLIB::ZLIB)
