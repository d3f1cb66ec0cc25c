gcasp_add_test(NAME segment_test
  SRCS primitive_labels_test.cc segment_input_test.cc segment_examples_test.cc segmentation_model_test.cc
       model_upgrade_test.cc
  DEPS gcasp::segment gcasp::shape nlohmann_json::nlohmann_json ${TORCH_LIBRARIES})
