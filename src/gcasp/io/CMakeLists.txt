gcasp_add_library(
  NAME io
  SRCS
    image_io.cc
    nocs_dataset.cc
    capture.cc
    dataset.cc
    detections.cc
  PUBLIC_DEPS gcasp::core opencv_core
  PRIVATE_DEPS opencv_imgcodecs opencv_imgproc nlohmann_json::nlohmann_json)
