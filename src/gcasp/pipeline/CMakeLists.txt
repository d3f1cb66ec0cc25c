# The per-frame pipeline and the whole-dataset jobs (gcasp reconstruct, estimate, ablate, segmentation examples): io and scene lookups around the
# estimator.
gcasp_add_library(
  NAME pipeline
  SRCS
    estimate_dataset.cc
    frame_pipeline.cc
    fuse.cc
    reconstruct.cc
    reconstruct_report.cc
    estimate_study.cc
    segment_examples.cc
  PUBLIC_DEPS gcasp::core gcasp::eval gcasp::estimate gcasp::io gcasp::qa gcasp::refine gcasp::motion gcasp::render gcasp::scene gcasp::shape gcasp::segment gcasp::detect
  PRIVATE_DEPS gcasp::geometry gcasp::mesh opencv_core nlohmann_json::nlohmann_json)
