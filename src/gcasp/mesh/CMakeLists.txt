find_package(OpenMP REQUIRED)
gcasp_add_library(
  NAME mesh
  SRCS
    triangle_mesh.cc
    mesh_io.cc
    mesh_check.cc
    marching_cubes.cc
    sdf_grid.cc
    simplify.cc
  PUBLIC_DEPS gcasp::core Eigen3::Eigen
  PRIVATE_DEPS assimp::assimp CGAL::CGAL gcasp_vtk OpenMP::OpenMP_CXX)
