gcasp_add_test(NAME pipeline_test
  SRCS estimate_study_test.cc segment_examples_test.cc
  DEPS gcasp::pipeline gcasp::synth gcasp::eval nlohmann_json::nlohmann_json)
target_compile_definitions(pipeline_test PRIVATE GCASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
