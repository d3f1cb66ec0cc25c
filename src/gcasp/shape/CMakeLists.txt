# The generative shape model (libtorch). Torch headers stay in this folder's
# .cc files (networks.h is internal); the public headers are torch-free.
find_package(OpenMP REQUIRED)
gcasp_add_library(
  NAME shape
  SRCS
    shape_manifest.cc
    shape_model.cc
    shape_training.cc
    latent_fit.cc
    shape_mesh.cc
    shape_eval.cc
    sphere_decoder.cc
    training_checkpoint.cc
    weights_file.cc
  PUBLIC_DEPS gcasp::core gcasp::mesh Eigen3::Eigen
  # eval: chamfer distances.
  # synth: the shape library's SDF sample files.
  # OpenMP: g_f's point blocks shared out among the threads.
  PRIVATE_DEPS gcasp::synth gcasp::eval ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
