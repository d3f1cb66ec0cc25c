gcasp_add_test(NAME eval_test
  SRCS box_iou_test.cc pose_error_test.cc map_test.cc eval_input_test.cc chamfer_test.cc
  DEPS gcasp::eval nlohmann_json::nlohmann_json)
