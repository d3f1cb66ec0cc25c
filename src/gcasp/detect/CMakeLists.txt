find_package(OpenMP REQUIRED)
# Finding and naming the objects of a frame without instance masks: object
# candidates from the depth (PCL, OpenCV) and the object classifier
# (libtorch; its headers stay in this folder's .cc files).
gcasp_add_library(
  NAME detect
  SRCS
    instance_candidates.cc
    object_classifier.cc
    classifier_examples.cc
    classifier_training.cc
    find_instances.cc
  PUBLIC_DEPS gcasp::core gcasp::io gcasp::refine Eigen3::Eigen
  # segment: the cloud frame of the network's input; shape: libtorch's
  # thread count, the weights file and the training checkpoint.
  PRIVATE_DEPS gcasp::segment gcasp::shape gcasp_pcl opencv_imgproc OpenMP::OpenMP_CXX
  ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
