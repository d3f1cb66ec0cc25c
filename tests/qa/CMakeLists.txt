gcasp_add_test(NAME qa_test
  SRCS inspect_test.cc
  DEPS gcasp::qa opencv_imgcodecs nlohmann_json::nlohmann_json)
