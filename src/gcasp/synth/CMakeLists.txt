find_package(OpenMP REQUIRED)
gcasp_add_library(
  NAME synth
  SRCS
    sdf_primitives.cc
    shape_families.cc
    sdf_sampling.cc
    shape_library.cc
    coverage.cc
    scene_generator.cc
  PUBLIC_DEPS gcasp::core gcasp::mesh gcasp::raycast
  # io: the NOCS layout rules (file names, mask and coord encodings) shared with the reader.
  # eval: chamfer distances for the coverage report.
  PRIVATE_DEPS gcasp::io gcasp::eval OpenMP::OpenMP_CXX opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)
