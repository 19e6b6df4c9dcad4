/// \file
/// \brief Fuzzes robot model loading as a LoadRobotModel upload does it: the description YAML,
/// the URDF and the files they name (meshes, SRDF). Input: description, NUL, URDF, then for each
/// file NUL, reference, NUL, its length in decimal, NUL, that many bytes (binary meshes hold NULs).
/// Only model::ModelError may come out; a loaded model must answer forward kinematics at its
/// neutral configuration with finite poses.

#include <map>

#include "fuzz_input.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/kinematics/kinematics_workspace.hpp"
#include "m3plan/model/model_error.hpp"
#include "m3plan/model/robot_description.hpp"
#include "m3plan/model/robot_model.hpp"
#include "m3plan/model/robot_resources.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  using namespace m3plan;
  fuzz::FieldReader input(data, size);
  const std::string descriptionYaml = input.field();
  const std::string urdfXml = input.field();
  std::map<std::string, std::string> files;
  while (!input.atEnd()) {
    std::string reference = input.field();
    files[std::move(reference)] = input.lengthPrefixed();
  }
  try {
    // No base directory: an upload's references resolve among its own files only.
    const auto description = model::parseRobotDescription(descriptionYaml, {}, "fuzz.description_yaml");
    const model::UploadedRobotResources resources(files);
    const auto robot = model::buildRobotModel(description, urdfXml, "fuzz.urdf_xml", resources);
    kinematics::KinematicsWorkspace workspace(*robot);
    const JointVector q = robot->neutralConfiguration();
    if (!kinematics::endEffectorPose(*robot, q, workspace).matrix().allFinite()) {
      fuzz::contractBroken("a loaded model's tip pose at its neutral configuration is not finite");
    }
    for (const auto& pose : kinematics::computeLinkPoses(*robot, q, workspace)) {
      if (!pose.matrix().allFinite()) fuzz::contractBroken("a loaded model's link pose is not finite");
    }
    fuzz::outcome("loaded " + robot->name());
  } catch (const model::ModelError& e) {
    fuzz::outcome(std::string("refused: ") + e.what());
  } catch (const std::exception& e) {
    fuzz::contractBroken(std::string("robot loading threw a non-ModelError: ") + e.what());
  }
  return 0;
}
