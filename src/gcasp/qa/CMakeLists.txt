gcasp_add_library(
  NAME qa
  SRCS
    inspect.cc
    contact_sheet.cc
  PUBLIC_DEPS gcasp::core gcasp::io gcasp::mesh gcasp::raycast
  PRIVATE_DEPS opencv_imgproc nlohmann_json::nlohmann_json )
