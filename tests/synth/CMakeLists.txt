gcasp_add_test(NAME synth_test
  SRCS shape_families_test.cc sdf_sampling_test.cc coverage_test.cc scene_generator_test.cc
  DEPS gcasp::synth gcasp::mesh gcasp::eval gcasp::io opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)
