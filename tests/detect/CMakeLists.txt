gcasp_add_test(NAME detect_test
  SRCS classifier_examples_test.cc find_instances_test.cc instance_candidates_test.cc object_classifier_test.cc
  DEPS gcasp::detect)
target_compile_definitions(detect_test PRIVATE GCASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
