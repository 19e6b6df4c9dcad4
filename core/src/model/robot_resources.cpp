#include "m3plan/model/robot_resources.hpp"

#include <cstdlib>
#include <sstream>

#include "../io/text_file.hpp"
#include "m3plan/model/model_error.hpp"

namespace m3plan::model {
namespace {

constexpr std::string_view kPackageScheme = "package://";
constexpr std::string_view kFileScheme = "file://";

std::vector<std::filesystem::path> searchList(const char* variable) {
  std::vector<std::filesystem::path> list;
  const char* value = std::getenv(variable);
  if (!value) return list;
  std::stringstream in(value);
  for (std::string entry; std::getline(in, entry, ':');) {
    if (!entry.empty()) list.emplace_back(entry);
  }
  return list;
}

std::string joined(const std::vector<std::filesystem::path>& list) {
  if (list.empty()) return "unset";
  std::string text;
  for (const auto& p : list) {
    if (!text.empty()) text += ':';
    text += p.string();
  }
  return text;
}

bool isFile(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec);
}

}  // namespace

FileRobotResources::FileRobotResources(std::filesystem::path baseDirectory,
                                       std::map<std::string, std::filesystem::path> packages)
    : baseDirectory_(std::move(baseDirectory)), packages_(std::move(packages)),
      m3planPath_(searchList("M3PLAN_PACKAGE_PATH")), rosPath_(searchList("ROS_PACKAGE_PATH")) {}

std::optional<std::filesystem::path> FileRobotResources::findPackage(const std::string& name) const {
  if (const auto it = packages_.find(name); it != packages_.end()) return it->second;
  for (const auto* list : {&m3planPath_, &rosPath_}) {
    for (const auto& dir : *list) {
      if (isFile(dir / name / "package.xml")) return dir / name;
      if (dir.filename() == name && isFile(dir / "package.xml")) return dir;
    }
  }
  return std::nullopt;
}

std::string FileRobotResources::searchedFor(const std::string& name) const {
  std::string packages;
  for (const auto& [known, dir] : packages_) {
    if (!packages.empty()) packages += ", ";
    packages += known + " → " + dir.string();
  }
  return "no package '" + name + "' in the description's packages (" + (packages.empty() ? "none" : packages) +
         "), M3PLAN_PACKAGE_PATH (" + joined(m3planPath_) + ") or ROS_PACKAGE_PATH (" + joined(rosPath_) +
         "); a directory there must hold " + name + "/package.xml";
}

std::filesystem::path FileRobotResources::locate(const std::string& reference) const {
  std::filesystem::path file;
  if (reference.starts_with(kPackageScheme)) {
    const std::string rest = reference.substr(kPackageScheme.size());
    const auto slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    if (name.empty() || slash == std::string::npos || slash + 1 == rest.size()) {
      throw ModelError("'" + reference + "' is not a package URI: package://NAME/path/to/file");
    }
    const auto root = findPackage(name);
    if (!root) throw ModelError("cannot resolve '" + reference + "': " + searchedFor(name));
    file = *root / rest.substr(slash + 1);
    if (!isFile(file)) {
      throw ModelError("cannot resolve '" + reference + "': package '" + name + "' is at " + root->string() +
                       " but has no file " + file.string());
    }
    return file;
  }
  file = reference.starts_with(kFileScheme) ? std::filesystem::path(reference.substr(kFileScheme.size()))
                                            : std::filesystem::path(reference);
  if (file.empty()) throw ModelError("empty file reference");
  if (file.is_relative()) file = baseDirectory_ / file;
  if (!isFile(file)) throw ModelError("cannot resolve '" + reference + "': no file " + file.lexically_normal().string());
  return file;
}

std::string FileRobotResources::read(const std::string& reference) const {
  const auto file = locate(reference);
  auto text = io::readTextFile(file);
  if (!text) throw ModelError("cannot read '" + reference + "' (" + file.string() + ")");
  return std::move(*text);
}

std::string UploadedRobotResources::read(const std::string& reference) const {
  if (const auto it = files_.find(reference); it != files_.end()) return it->second;
  std::string known;
  for (const auto& [name, content] : files_) {
    if (!known.empty()) known += ", ";
    known += name;
  }
  throw ModelError("'" + reference + "' is not among the files uploaded with the model (" +
                   (known.empty() ? "none" : known) + "); upload it under that exact name");
}

std::string RecordingRobotResources::read(const std::string& reference) const {
  if (const auto it = read_.find(reference); it != read_.end()) return it->second;
  std::string content = inner_.read(reference);
  read_.emplace(reference, content);
  return content;
}

}  // namespace m3plan::model
