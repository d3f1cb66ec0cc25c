# All third-party packages, found once. Each module folder declares which it links.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d video)
find_package(nlohmann_json 3 REQUIRED)
find_package(glog REQUIRED)
find_package(Threads REQUIRED)
# SHA-256 of model weights (core/file_util).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
# Networks (src/gcasp/shape only; torch headers stay in its .cc files).
find_package(Torch REQUIRED)
# PCL: the kd-tree and sample consensus (and what they need); its headers
# stay in .cc files. Not pcl_io: it drags in VTK, Qt and GL.
find_package(PCL 1.12 REQUIRED COMPONENTS common kdtree sample_consensus)
if(NOT TARGET gcasp_pcl)
  add_library(gcasp_pcl INTERFACE)
  target_include_directories(gcasp_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
  target_link_libraries(gcasp_pcl INTERFACE ${PCL_LIBRARIES})
  target_compile_definitions(gcasp_pcl INTERFACE ${PCL_DEFINITIONS})
endif()
find_package(CLI11 2 REQUIRED)
# Meshes: assimp (I/O), CGAL (checks), VTK (marching cubes; Debian's VTK is
# the one PCL uses). Their headers stay in src/gcasp/mesh/*.cc.
find_package(assimp REQUIRED)
find_package(CGAL REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore)
if(NOT TARGET gcasp_vtk)
  add_library(gcasp_vtk INTERFACE)
  target_link_libraries(gcasp_vtk INTERFACE VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore)
endif()
# Ray casting.
find_package(embree 3 REQUIRED)
if(GCASP_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
# Off-screen OpenGL (src/gcasp/render): OSMesa only. It exports every GL
# entry point itself, so nothing links libGL / OpenGL::GL, and no loader.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)
