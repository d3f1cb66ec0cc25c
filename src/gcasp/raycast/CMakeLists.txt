find_package(OpenMP REQUIRED)
gcasp_add_library(
  NAME raycast
  SRCS
    closest_point_tree.cc
    embree_device.cc
    ray_caster.cc
  PUBLIC_DEPS gcasp::core gcasp::mesh opencv_core
  PRIVATE_DEPS embree OpenMP::OpenMP_CXX)
# Its 32-byte SIMD helpers are always inlined: GCC's note that passing them
# without AVX changes the ABI does not apply.
set_source_files_properties(closest_point_tree.cc PROPERTIES COMPILE_OPTIONS -Wno-psabi)
