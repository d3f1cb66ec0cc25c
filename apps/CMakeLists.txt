add_executable(gcasp
  gcasp/main.cc
  gcasp/flag_names.cc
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
# `gcasp --version`: the project's version and, in a git checkout, the commit it was built from.
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE GCASP_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
set_source_files_properties(gcasp/main.cc PROPERTIES COMPILE_DEFINITIONS
                            "GCASP_VERSION=\"${PROJECT_VERSION}\";GCASP_GIT_DESCRIBE=\"${GCASP_GIT_DESCRIBE}\"")
