gcasp_add_library(
  NAME qa
  SRCS
    inspect.cc
    contact_sheet.cc
    coverage_sheet.cc
    depth_compare.cc
    overlay.cc
    render_qa.cc
    shape_report.cc
    segmentation_pictures.cc
    instance_pictures.cc
  PUBLIC_DEPS gcasp::core gcasp::eval gcasp::io gcasp::mesh gcasp::raycast gcasp::synth gcasp::scene gcasp::render gcasp::shape gcasp::segment gcasp::detect
  PRIVATE_DEPS opencv_imgproc nlohmann_json::nlohmann_json )
