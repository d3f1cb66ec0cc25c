gcasp_add_test(NAME qa_test
  SRCS inspect_test.cc shape_report_test.cc
  DEPS gcasp::qa opencv_imgcodecs nlohmann_json::nlohmann_json)
gcasp_add_test(NAME render_qa_test
  SRCS render_qa_test.cc ../render/tabletop_meshes.cc
  DEPS gcasp::qa gcasp::geometry opencv_imgcodecs opencv_imgproc nlohmann_json::nlohmann_json)
