// Writes the bundled example capture (assets/examples/tabletop):
//   build/tests/make_example_capture assets/examples/tabletop
#include <iostream>

#include "gcasp/core/camera.h"
#include "support/sdf_scene.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_example_capture OUTPUT_DIR\n";
    return 2;
  }
  gcasp::testing::WriteExampleCapture(argv[1], gcasp::testing::ExampleTabletop(), gcasp::NocsRealIntrinsics(), 3);
  std::cout << "wrote " << argv[1] << "\n";
  return 0;
}
