gcasp_add_test(NAME shape_test
  SRCS shape_model_test.cc bundled_models_test.cc networks_test.cc weights_file_test.cc
  DEPS gcasp::shape gcasp::synth gcasp::mesh nlohmann_json::nlohmann_json ${TORCH_LIBRARIES})
target_compile_definitions(shape_test PRIVATE GCASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
