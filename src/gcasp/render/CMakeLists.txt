# Off-screen rendering through OSMesa (never libGL: OSMesa exports the GL
# entry points itself). Shaders are embedded from shaders/ at build time.
include(EmbedFiles)
gcasp_embed_files(embedded_shader_sources
  HEADER gcasp/render/embedded_shaders.h
  NAMESPACE gcasp::shaders
  FILES shaders/mesh.vert shaders/mesh.frag)
gcasp_add_library(
  NAME render
  SRCS
    projection.cc
    renderer.cc
    ${embedded_shader_sources}
  PUBLIC_DEPS gcasp::core gcasp::mesh opencv_core
  PRIVATE_DEPS PkgConfig::OSMesa opencv_imgproc)
target_include_directories(gcasp_render PRIVATE ${CMAKE_BINARY_DIR}/generated)
