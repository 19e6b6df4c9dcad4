// m3plan-mkenv: rasterises the environment of a problem or environment YAML file into an OctoMap
// `.bt` file.  Usage: m3plan-mkenv <scene-or-environment.yaml> <out.bt>

#include <iostream>

#include "m3plan/world/environment.hpp"
#include "m3plan/world/problem.hpp"
#include "m3plan/world/world_error.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: m3plan-mkenv <scene-or-environment.yaml> <out.bt>\n"
                 "Writes the environment (inline primitives or a referenced octree) as an OctoMap .bt file.\n";
    return 2;
  }
  try {
    const auto env = m3plan::world::loadEnvironmentSpec(argv[1]);
    m3plan::world::writeBinaryOctree(*env, argv[2]);
    std::cout << argv[2] << ": " << env->occupiedLeafCount() << " occupied leaves at " << env->resolution()
              << " m resolution\n";
  } catch (const std::exception& e) {
    std::cerr << "m3plan-mkenv: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
