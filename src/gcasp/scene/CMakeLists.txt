gcasp_add_library(
  NAME scene
  SRCS
    scene.cc
    model_lookup.cc
    scene_export.cc
  PUBLIC_DEPS gcasp::core gcasp::mesh
  PRIVATE_DEPS assimp::assimp nlohmann_json::nlohmann_json)
