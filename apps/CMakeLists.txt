add_executable(gcasp
  gcasp/main.cc
  gcasp/eval_command.cc
  gcasp/inspect_command.cc
  gcasp/bench_command.cc
  gcasp/synth_command.cc
  gcasp/synth_scenes_command.cc
  gcasp/render_command.cc
  gcasp/train_command.cc
  gcasp/shape_command.cc
  gcasp/estimate_command.cc
  gcasp/ablate_command.cc
  gcasp/segment_command.cc
  gcasp/reconstruct_command.cc
  gcasp/model_command.cc
  gcasp/instances_command.cc)
target_link_libraries(gcasp PRIVATE gcasp::core gcasp::io gcasp::eval gcasp::qa gcasp::render gcasp::mesh gcasp::synth gcasp::shape gcasp::pipeline gcasp::estimate gcasp::segment gcasp::detect nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_options(gcasp PRIVATE -Wall -Wextra -Wno-unused-parameter)
