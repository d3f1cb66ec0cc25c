gcasp_add_test(NAME shape_test
  SRCS shape_model_test.cc
  DEPS gcasp::shape gcasp::synth gcasp::mesh nlohmann_json::nlohmann_json)
