gcasp_add_test(NAME io_test
  SRCS image_io_test.cc nocs_dataset_test.cc capture_test.cc dataset_test.cc detections_test.cc
  DEPS gcasp::io gcasp::geometry opencv_imgcodecs opencv_imgproc nlohmann_json::nlohmann_json)
