// Environments: primitives rasterised into octrees, .bt/.ot round trips, and refusal of corrupt,
// empty, truncated and oversized files with precise messages.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "m3plan/world/environment.hpp"
#include "m3plan/world/world_error.hpp"

namespace m3plan::world {
namespace {

using ::testing::HasSubstr;

const Eigen::AlignedBox3d kWorkspace(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 10, 3));

std::vector<ObstaclePrimitive> sampleObstacles() {
  ObstaclePrimitive box;
  box.center = {3, 3};
  box.size = {2, 1};
  box.yaw = 0.5;
  box.height = 1.0;
  ObstaclePrimitive cylinder;
  cylinder.type = ObstaclePrimitive::Type::Cylinder;
  cylinder.center = {7, 7};
  cylinder.radius = 0.5;
  cylinder.height = 2.0;
  ObstaclePrimitive beam;
  beam.center = {5, 8};
  beam.size = {4, 0.3};
  beam.zMin = 1.5;
  beam.height = 0.3;
  return {box, cylinder, beam};
}

std::filesystem::path tempFile(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("m3plan_env_test_" + std::to_string(::getpid()) + "_" + name);
}

std::string loadError(const std::filesystem::path& path, const EnvironmentLimits& limits = {}) {
  try {
    loadEnvironmentFile(path, kWorkspace, limits);
  } catch (const WorldError& e) {
    return e.what();
  }
  return "<loaded without error>";
}

void writeBytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

TEST(Environment, PrimitivesAreRasterised) {
  const auto env = buildEnvironment(sampleObstacles(), 0.05, kWorkspace, "test");
  EXPECT_DOUBLE_EQ(env->resolution(), 0.05);
  EXPECT_TRUE(env->isOccupied({3, 3, 0.5}));
  EXPECT_TRUE(env->isOccupied({3 + 0.9 * std::cos(0.5), 3 + 0.9 * std::sin(0.5), 0.2}));  // along the rotated box
  EXPECT_FALSE(env->isOccupied({3 + 0.9, 3 - 0.4, 0.2}));  // inside the unrotated footprint only
  EXPECT_FALSE(env->isOccupied({3, 3, 1.2}));              // above the box
  EXPECT_TRUE(env->isOccupied({7.3, 7.2, 1.9}));
  EXPECT_FALSE(env->isOccupied({7.45, 7.45, 1.0}));         // outside the cylinder's radius
  EXPECT_TRUE(env->isOccupied({5, 8, 1.6}));               // the beam
  EXPECT_FALSE(env->isOccupied({5, 8, 1.0}));              // under the beam is free
  EXPECT_GT(env->occupiedLeafCount(), 100u);
  EXPECT_TRUE(env->workspace().isApprox(kWorkspace));
}

// Found by tests/fuzz/problem_fuzzer: an obstacle 1e110 m wide overflowed the voxel index, and a
// large one at a fine resolution would have been rasterised for hours.
TEST(Environment, ObstaclesAreClippedToTheWorkspaceAndTheirVoxelsCounted) {
  ObstaclePrimitive wall;
  wall.center = {5, 5};
  wall.size = {1e110, 0.2};
  wall.height = 1.0;
  const auto clipped = buildEnvironment({wall}, 0.1, kWorkspace, "huge wall");
  EXPECT_TRUE(clipped->isOccupied({5, 5, 0.5}));
  EXPECT_TRUE(clipped->isOccupied({kWorkspace.max().x() + 2.9, 5, 0.5}));   // within the clip margin
  EXPECT_FALSE(clipped->isOccupied({kWorkspace.max().x() + 3.5, 5, 0.5}));  // beyond it
  ObstaclePrimitive far = wall;
  far.size = {1, 1};
  far.center = {1e6, 1e6};
  EXPECT_EQ(buildEnvironment({far}, 0.1, kWorkspace, "far")->occupiedLeafCount(), 0u);
  ObstaclePrimitive block;
  block.center = {5, 5};
  block.size = {8, 8};
  block.height = 2.0;
  try {
    buildEnvironment({block}, 0.005, kWorkspace, "fine block");  // 1600 x 1600 x 400 voxels
    FAIL() << "rasterised";
  } catch (const WorldError& e) {
    EXPECT_THAT(e.what(), HasSubstr("fine block: the obstacles cover more than 50000000 voxels at resolution 0.005"));
  }
}

TEST(Environment, BinaryRoundTrip) {
  const auto env = buildEnvironment(sampleObstacles(), 0.05, kWorkspace, "test");
  const auto path = tempFile("round.bt");
  writeBinaryOctree(*env, path);
  const auto loaded = loadEnvironmentFile(path, kWorkspace);
  EXPECT_DOUBLE_EQ(loaded->resolution(), 0.05);
  EXPECT_EQ(loaded->occupiedLeafCount(), env->occupiedLeafCount());
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> x(0, 10), z(0, 2.5);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p(x(rng), x(rng), z(rng));
    ASSERT_EQ(loaded->isOccupied(p), env->isOccupied(p)) << p.transpose();
  }
  std::filesystem::remove(path);
}

TEST(Environment, BytesInMemoryLoadLikeTheFile) {
  const auto env = buildEnvironment(sampleObstacles(), 0.05, kWorkspace, "test");
  const auto path = tempFile("bytes.bt");
  writeBinaryOctree(*env, path);
  const auto fromBytes = loadEnvironmentBytes(readBytes(path), "upload", kWorkspace);
  EXPECT_EQ(fromBytes->occupiedLeafCount(), env->occupiedLeafCount());
  EXPECT_EQ(fromBytes->source(), "upload");
  EXPECT_TRUE(fromBytes->isOccupied({3, 3, 0.5}));
  EnvironmentLimits small;
  small.maxFileBytes = 16;
  try {
    loadEnvironmentBytes(readBytes(path), "upload", kWorkspace, small);
    FAIL() << "an oversized octree loaded";
  } catch (const WorldError& e) {
    EXPECT_THAT(e.what(), HasSubstr("upload: octree is too large"));
  }
  std::filesystem::remove(path);
}

TEST(Environment, FullFormatRoundTrip) {
  const auto env = buildEnvironment(sampleObstacles(), 0.1, kWorkspace, "test");
  const auto path = tempFile("round.ot");
  ASSERT_TRUE(env->octree()->write(path.string()));
  const auto loaded = loadEnvironmentFile(path, kWorkspace);
  EXPECT_EQ(loaded->occupiedLeafCount(), env->occupiedLeafCount());
  EXPECT_TRUE(loaded->isOccupied({3, 3, 0.5}));
  EXPECT_FALSE(loaded->isOccupied({5, 5, 0.5}));
  std::filesystem::remove(path);
}

class CorruptOctree : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto env = buildEnvironment(sampleObstacles(), 0.05, kWorkspace, "test");
    writeBinaryOctree(*env, good_);
    bytes_ = readBytes(good_);
  }
  void TearDown() override {
    std::filesystem::remove(good_);
    std::filesystem::remove(bad_);
  }
  std::string errorFor(const std::string& bytes, const EnvironmentLimits& limits = {}) {
    writeBytes(bad_, bytes);
    return loadError(bad_, limits);
  }
  std::filesystem::path good_ = tempFile("good.bt"), bad_ = tempFile("bad.bt");
  std::string bytes_;
};

TEST_F(CorruptOctree, EmptyFile) { EXPECT_THAT(errorFor(""), HasSubstr("invalid octree file: empty file")); }

TEST_F(CorruptOctree, TruncatedData) {
  EXPECT_THAT(errorFor(bytes_.substr(0, bytes_.size() / 2)), HasSubstr("truncated"));
  EXPECT_THAT(errorFor(bytes_.substr(0, bytes_.size() - 1)), HasSubstr("truncated"));
}

TEST_F(CorruptOctree, TruncatedHeader) {
  EXPECT_THAT(errorFor(bytes_.substr(0, bytes_.find("data"))), HasSubstr("truncated header"));
}

TEST_F(CorruptOctree, TrailingGarbage) { EXPECT_THAT(errorFor(bytes_ + "xyz"), HasSubstr("bytes after the last node")); }

TEST_F(CorruptOctree, FlippedBitsAreCaught) {
  // Every single-byte corruption of the data is refused or yields a consistent tree; none crashes.
  const auto dataStart = bytes_.find("data\n") + 5;
  std::mt19937_64 rng(2);
  int refused = 0;
  for (int i = 0; i < 200; ++i) {
    std::string b = bytes_;
    const auto pos = dataStart + rng() % (b.size() - dataStart);
    b[pos] = static_cast<char>(b[pos] ^ (1 << (rng() % 8)));
    if (errorFor(b) != "<loaded without error>") ++refused;
  }
  EXPECT_GT(refused, 100);
}

TEST_F(CorruptOctree, NotAnOctomapFile) {
  EXPECT_THAT(errorFor("P6\n10 10\n255\n"), HasSubstr("not an OctoMap file"));
  EXPECT_THAT(errorFor("just some text without newline"), HasSubstr("not an OctoMap file"));
}

TEST_F(CorruptOctree, BadResolution) {
  std::string b = bytes_;
  b.replace(b.find("res 0.05"), 8, "res -1.0");
  EXPECT_THAT(errorFor(b), HasSubstr("'res' is not a positive number"));
  b = bytes_;
  b.replace(b.find("res 0.05"), 8, "res 50.0");
  EXPECT_THAT(errorFor(b), HasSubstr("outside [0.005"));
}

TEST_F(CorruptOctree, WrongTreeType) {
  std::string b = bytes_;
  b.replace(b.find("id OcTree"), 9, "id ColorOcTree");
  EXPECT_THAT(errorFor(b), HasSubstr("unsupported tree type 'ColorOcTree'"));
}

TEST_F(CorruptOctree, HugeDeclaredSize) {
  std::string b = bytes_;
  const auto pos = b.find("size ");
  b.replace(pos, b.find('\n', pos) - pos, "size 99999999999");
  EXPECT_THAT(errorFor(b), HasSubstr("too large: header declares 99999999999 nodes"));
}

TEST_F(CorruptOctree, SizeMismatch) {
  std::string b = bytes_;
  const auto pos = b.find("size ");
  b.replace(pos, b.find('\n', pos) - pos, "size 7");
  EXPECT_THAT(errorFor(b), HasSubstr("header declares 7 nodes but the data holds"));
}

TEST_F(CorruptOctree, FileOverTheByteLimit) {
  EnvironmentLimits limits;
  limits.maxFileBytes = 100;
  EXPECT_THAT(errorFor(bytes_, limits), HasSubstr("octree file is too large"));
}

TEST_F(CorruptOctree, TooManyNodes) {
  EnvironmentLimits limits;
  limits.maxNodes = 50;
  EXPECT_THAT(errorFor(bytes_, limits), HasSubstr("too large"));
}

TEST(Environment, MissingFile) {
  EXPECT_THAT(loadError("/nonexistent/map.bt"), HasSubstr("/nonexistent/map.bt: cannot read octree file"));
}

}  // namespace
}  // namespace m3plan::world
