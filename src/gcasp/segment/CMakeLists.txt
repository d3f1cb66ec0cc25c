# The part segmentation network (libtorch): points in, a semantic primitive
# or dust per point out. Torch headers stay in this folder's .cc files
# (segment_networks.h is internal); the public headers are torch-free.
gcasp_add_library(
  NAME segment
  SRCS
    primitive_labels.cc
    segment_input.cc
    segment_examples.cc
    segmentation_manifest.cc
    segmentation_model.cc
    segment_training.cc
    model_upgrade.cc
  PUBLIC_DEPS gcasp::core Eigen3::Eigen
  # shape: libtorch's thread count (torch_threads.h).
  PRIVATE_DEPS gcasp::shape
  ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
