/// \file
/// \brief Writes the fuzz targets' seed corpora (`seed-*` files in tests/fuzz/corpus/<target>/)
/// from the shipped robots and scenes: valid inputs of every kind a target takes, so fuzzing
/// starts deep inside the parsers. Findings kept as regression inputs live beside them under
/// other names and are left alone. Run after a format change:
///   build/tests/fuzz/m3plan-make-fuzz-seeds [corpus dir, default tests/fuzz/corpus]

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "m3plan/model/robot_model.hpp"
#include "m3plan/model/robot_resources.hpp"
#include "m3plan/world/environment.hpp"
#include "m3plan/world/obstacle_primitive.hpp"
#include "m3plan/world/problem.hpp"
#include "scene_upload.hpp"
#include "fuzz_worlds.hpp"
#include "service_fixture.hpp"

namespace {

using namespace m3plan;
namespace fs = std::filesystem;

const fs::path kSource = M3PLAN_SOURCE_DIR;

void writeSeed(const fs::path& dir, const std::string& name, const std::string& content) {
  fs::create_directories(dir);
  std::ofstream out(dir / ("seed-" + name), std::ios::binary);
  out << content;
  if (!out) throw std::runtime_error((dir / name).string() + ": cannot write");
}

/// robot_description_fuzzer's input (see there).
std::string robotInput(const fs::path& description) {
  model::RobotFiles files;
  model::loadRobotModel(description, &files);
  std::string input = files.descriptionYaml + '\0' + files.urdfXml;
  for (const auto& [reference, content] : files.files) {
    input += '\0' + reference + '\0' + std::to_string(content.size()) + '\0' + content;
  }
  return input;
}

/// Scene (a)'s team in a small room (fast to rasterise, so mutations of it stay quick to run),
/// its obstacle inline or in the octree file `room.bt`.
std::string smallRoomProblem(bool octreeFile = false) {
  YAML::Node scene = YAML::LoadFile((kSource / "configs/scenes/a.yaml").string());
  scene["name"] = "small-room";
  scene["description"] = "scene (a)'s team in an 8 m x 15 m room";
  YAML::Node environment;
  environment["resolution"] = 0.1;
  const auto room = fuzz::roomWorkspace();
  environment["workspace"]["min"] = std::vector<double>(room.min().data(), room.min().data() + 3);
  environment["workspace"]["max"] = std::vector<double>(room.max().data(), room.max().data() + 3);
  YAML::Node obstacle;
  obstacle["cylinder"]["center"] = std::vector<double>{5.0, 7.5};
  obstacle["cylinder"]["radius"] = 0.5;
  obstacle["cylinder"]["height"] = 2.0;
  environment["obstacles"].push_back(obstacle);
  if (octreeFile) {
    environment.remove("obstacles");
    environment.remove("resolution");
    environment["file"] = "room.bt";
  }
  scene["environment"] = environment;
  scene["goal"]["xyz"] = std::vector<double>{6.8, 7.5, 1.0};
  scene["bounds"]["x"] = std::vector<double>{0.5, 7.5};
  YAML::Emitter out;
  out << scene;
  return out.c_str();
}

}  // namespace

int main(int argc, char** argv) try {
  const fs::path corpus = argc > 1 ? fs::path(argv[1]) : kSource / "tests/fuzz/corpus";

  // Robot models: the shipped primitive robots and the mesh robot with its meshes and SRDF.
  for (const char* robot : {"ur5_omni", "iiwa14_omni", "ur5_omni_mesh"}) {
    writeSeed(corpus / "robot_description_fuzzer", robot, robotInput(kSource / "configs/robots" / (std::string(robot) + ".yaml")));
  }

  // Octrees: both file formats, pruned and unpruned, one empty.
  {
    const Eigen::AlignedBox3d room(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(6, 4, 3));
    const auto pillars = world::buildEnvironment({fuzz::cylinder(2, 2, 0.3, 2.0), fuzz::box(4.5, 1.0, 1.0, 1.5, 1.2)}, 0.2, room, "pillars");
    const auto overhang = world::buildEnvironment({fuzz::box(3, 2, 2.0, 1.0, 0.3, 1.5)}, 0.1, room, "overhang");
    const auto empty = world::buildEnvironment({}, 0.25, room, "empty");
    const fs::path dir = corpus / "octree_fuzzer";
    writeSeed(dir, "pillars.bt", fuzz::binaryOctree(*pillars));
    writeSeed(dir, "pillars.ot", fuzz::fullOctree(*pillars));
    writeSeed(dir, "overhang.bt", fuzz::binaryOctree(*overhang));
    writeSeed(dir, "empty.bt", fuzz::binaryOctree(*empty));
  }

  // Problem files: every shipped scene, the test scenes and one with an octree file.
  {
    const fs::path dir = corpus / "problem_fuzzer";
    for (const auto& entry : fs::directory_iterator(kSource / "configs/scenes")) {
      writeSeed(dir, entry.path().filename().string(), cli::readFile(entry.path()));
    }
    writeSeed(dir, "decoupled_trap.yaml", cli::readFile(kSource / "tests/data/decoupled_trap.yaml"));
    writeSeed(dir, "small_room.yaml", smallRoomProblem());
    writeSeed(dir, "octree_file.yaml", smallRoomProblem(true));
  }

  // Requests, built against the service the request fuzzers run (scene (a) preloaded).
  const auto a = world::loadProblem(kSource / "configs/scenes/a.yaml");
  const auto serialized = [](const google::protobuf::Message& message) { return message.SerializeAsString(); };
  {
    const fs::path dir = corpus / "plan_request_fuzzer";
    v1::PlanObjectPathRequest plain;
    plain.set_problem_id("a");
    writeSeed(dir, "problem-a.bin", serialized(plain));

    v1::PlanObjectPathRequest tuned = plain;
    tuned.set_planner("BKPIECE1");
    tuned.set_framework("schf");
    tuned.set_threshold(0.3);
    tuned.set_time_limit_s(0.5);
    tuned.set_seed(7);
    tuned.set_threads(1);
    tuned.set_request_id("fuzz-seed");
    tuned.mutable_metric()->set_name("dexterity_clearance");
    tuned.mutable_sampler()->set_name("semi_coupled");
    auto* tuning = tuned.mutable_tuning();
    tuning->set_range(1.5);
    tuning->set_edge_resolution_m(0.1);
    tuning->set_guide_bias(0.2);
    tuning->set_simplify(false);
    tuning->set_closed_chain_tolerance(0.01);
    tuning->set_resolver_max_evaluations(40);
    writeSeed(dir, "tuned.bin", serialized(tuned));

    v1::PlanObjectPathRequest overridden = plain;
    server::writePose(a.startObjectPose, overridden.mutable_start_object_pose());
    for (const auto& q : a.startConfigurations) server::writeConfiguration(q, overridden.add_start_configurations());
    Pose goal = a.goalObjectPose;
    goal.translation().x() -= 4.0;
    server::writePose(goal, overridden.mutable_goal_object_pose());
    server::writeBounds(a.objectBounds, overridden.mutable_bounds());
    writeSeed(dir, "overrides.bin", serialized(overridden));

    v1::PlanObjectPathRequest inlined;
    auto* problem = inlined.mutable_inline_problem();
    problem->set_problem_yaml(smallRoomProblem());
    for (const char* robot : {"iiwa14_omni", "ur5_omni"}) {
      (*problem->mutable_references())[std::string("../robots/") + robot + ".yaml"] = robot;
    }
    writeSeed(dir, "inline-by-reference.bin", serialized(inlined));

    v1::PlanObjectPathRequest uploaded;
    *uploaded.mutable_inline_problem() = cli::selfContainedScene(kSource / "configs/scenes/a.yaml");
    uploaded.mutable_inline_problem()->set_problem_yaml(smallRoomProblem(true));
    (*uploaded.mutable_inline_problem()->mutable_environments())["room.bt"] = fuzz::roomSource();
    writeSeed(dir, "inline-uploaded.bin", serialized(uploaded));
  }
  {
    const fs::path dir = corpus / "resolve_request_fuzzer";
    v1::ResolveRedundancyRequest start;
    start.set_problem_id("a");
    for (std::size_t i = 0; i < a.startConfigurations.size(); ++i) {
      auto* query = start.add_queries();
      query->set_robot(a.team->members[i].name);
      Pose pose = a.startObjectPose;
      pose.translation().x() += 0.05;
      server::writePose(pose, query->mutable_object_pose());
      server::writeConfiguration(a.startConfigurations[i], query->mutable_current());
    }
    writeSeed(dir, "problem-a.bin", serialized(start));

    v1::ResolveRedundancyRequest busy = start;
    busy.set_max_evaluations(60);
    busy.set_time_budget_s(0.005);
    busy.set_dynamic_safe_distance_m(1.5);
    busy.mutable_metric()->set_name("manipulability");
    auto* pedestrian = busy.add_obstacles();
    pedestrian->set_id("pedestrian");
    pedestrian->mutable_position()->set_x(a.startObjectPose.translation().x() + 1.0);
    pedestrian->mutable_position()->set_y(a.startObjectPose.translation().y());
    pedestrian->mutable_position()->set_z(0.9);
    pedestrian->set_radius_m(0.3);
    auto* base = busy.mutable_queries(0)->mutable_nominal_base();
    base->set_x_m(a.startConfigurations[0][0]);
    base->set_y_m(a.startConfigurations[0][1] - 0.1);
    base->set_yaw_rad(a.startConfigurations[0][2]);
    writeSeed(dir, "obstacles.bin", serialized(busy));

    v1::ResolveRedundancyRequest standalone;
    standalone.mutable_standalone()->set_robot_id("ur5_omni");
    standalone.mutable_standalone()->set_environment_id("room");
    standalone.mutable_standalone()->mutable_object_size()->set_x(0.3);
    standalone.mutable_standalone()->mutable_object_size()->set_y(0.3);
    standalone.mutable_standalone()->mutable_object_size()->set_z(0.05);
    auto* query = standalone.add_queries();
    const auto& member = a.team->members[1];
    const Pose grasp = a.startObjectPose * member.grasp;
    server::writePose(grasp, query->mutable_grasp_pose());
    server::writeConfiguration(a.startConfigurations[1], query->mutable_current());
    writeSeed(dir, "standalone.bin", serialized(standalone));
  }
  std::cout << "wrote the seed corpora under " << corpus << "\n";
  return 0;
} catch (const std::exception& e) {
  std::cerr << "m3plan-make-fuzz-seeds: " << e.what() << "\n";
  return 1;
}
