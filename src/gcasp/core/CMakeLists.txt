gcasp_add_library(
  NAME core
  SRCS
    category.cc
    camera.cc
    sim3.cc
    frame.cc
    nocs.cc
    backproject.cc
    file_util.cc
    file_lock.cc
    interrupt.cc
    output_path.cc
    logging.cc
    progress.cc
    resources.cc
    tensor_file.cc
  PUBLIC_DEPS Eigen3::Eigen opencv_core glog::glog
  PRIVATE_DEPS opencv_imgcodecs OpenSSL::Crypto nlohmann_json::nlohmann_json)
