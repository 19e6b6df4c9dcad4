#pragma once
/// \file
/// \brief Where the files a robot description and its URDF name (meshes, the SRDF) come from.
///
/// A reference is resolved as written: `package://NAME/path` (ROS), `file:///absolute/path`,
/// `file://relative/path` or a plain path (relative to the description's directory). On this
/// machine FileRobotResources finds them; for a model uploaded to the server,
/// UploadedRobotResources holds the request's files and nothing is read from disk.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace m3plan::model {

/// \brief Reads a file a robot model names; shared read-only while a model is built.
class RobotResources {
 public:
  virtual ~RobotResources() = default;
  /// \brief The content of the file `reference` names. Throws ModelError naming the reference
  /// and where it was looked for.
  virtual std::string read(const std::string& reference) const = 0;
};

/// \brief The files of a robot model as the server receives them: the description, the URDF
/// and every other file they name, by the reference as written.
struct RobotFiles {
  std::string descriptionYaml;
  std::string urdfXml;
  std::map<std::string, std::string> files;
};

/// \brief References resolved on this machine. `package://NAME/…` is looked up in the
/// description's `packages:` map (NAME → package directory), then in each directory of
/// `M3PLAN_PACKAGE_PATH` and then of `ROS_PACKAGE_PATH` (colon-separated lists; a directory either
/// holds `NAME/package.xml` or is itself the package `NAME` with a `package.xml`).
class FileRobotResources final : public RobotResources {
 public:
  /// \brief `baseDirectory` anchors relative references; the two search lists are read from the
  /// environment now.
  FileRobotResources(std::filesystem::path baseDirectory, std::map<std::string, std::filesystem::path> packages);

  std::string read(const std::string& reference) const override;
  /// \brief The file `reference` names, or a ModelError saying which directories were searched.
  std::filesystem::path locate(const std::string& reference) const;

 private:
  std::optional<std::filesystem::path> findPackage(const std::string& name) const;
  std::string searchedFor(const std::string& name) const;

  std::filesystem::path baseDirectory_;
  std::map<std::string, std::filesystem::path> packages_;
  std::vector<std::filesystem::path> m3planPath_;
  std::vector<std::filesystem::path> rosPath_;
};

/// \brief Files given with a request, looked up by the reference exactly as written.
class UploadedRobotResources final : public RobotResources {
 public:
  /// \brief `files` must outlive this object.
  explicit UploadedRobotResources(const std::map<std::string, std::string>& files) : files_(files) {}
  std::string read(const std::string& reference) const override;

 private:
  const std::map<std::string, std::string>& files_;
};

/// \brief Passes reads on to another RobotResources and keeps what it read: the files a client
/// uploads with a model it loaded locally.
class RecordingRobotResources final : public RobotResources {
 public:
  /// \brief `inner` must outlive this object.
  explicit RecordingRobotResources(const RobotResources& inner) : inner_(inner) {}
  std::string read(const std::string& reference) const override;
  /// \brief Every reference read so far with its content.
  const std::map<std::string, std::string>& files() const { return read_; }

 private:
  const RobotResources& inner_;
  mutable std::map<std::string, std::string> read_;
};

}  // namespace m3plan::model
