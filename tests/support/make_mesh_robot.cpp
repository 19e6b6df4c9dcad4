// m3plan-make-mesh-robot: writes the mesh version of a primitive robot as a ROS package. The
// shipped configs/robots/ur5_omni_mesh/ is its output for configs/robots/ur5_omni.urdf (a test
// checks that the files match what it writes now):
//   m3plan-make-mesh-robot configs/robots/ur5_omni.urdf ur5_omni_mesh configs/robots/ur5_omni_mesh

#include <fstream>
#include <iostream>
#include <sstream>

#include "mesh_robot.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: m3plan-make-mesh-robot PRIMITIVE.urdf PACKAGE_NAME OUTPUT_DIRECTORY\n";
    return 2;
  }
  try {
    std::ifstream in(argv[1], std::ios::binary);
    if (!in) throw std::runtime_error(std::string(argv[1]) + ": cannot open");
    std::stringstream text;
    text << in.rdbuf();
    const auto files = m3plan::test::makeMeshRobot(text.str(), {argv[2]});
    m3plan::test::writePackage(files, argv[3]);
    std::cout << "wrote " << files.size() << " files to " << argv[3] << '\n';
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "m3plan-make-mesh-robot: " << e.what() << '\n';
    return 1;
  }
}
