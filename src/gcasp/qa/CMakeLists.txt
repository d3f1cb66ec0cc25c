gcasp_add_library(
  NAME qa
  SRCS
    inspect.cc
  PUBLIC_DEPS gcasp::core gcasp::io
  PRIVATE_DEPS opencv_imgproc nlohmann_json::nlohmann_json )
