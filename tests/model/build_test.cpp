// model/build.hpp for the front ends that read an arm from a file of their own: urdf_file_spec
// (a URDF or a scenario, by its first character) and make_robot with the front end's key names.

#include "fuzzyforce/model/build.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>

namespace fs = std::filesystem;

namespace fuzzyforce {
namespace {

const std::string kPlanar = std::string(FF_SOURCE_DIR) + "/robots/planar_2link.urdf";

class Files : public testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("ff_model_build_" + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }
  // the planar URDF with `from` replaced by `to` (once)
  std::string planar_with(const std::string& from, const std::string& to) const {
    std::ifstream in(kPlanar);
    std::string text{std::istreambuf_iterator<char>(in), {}};
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return write("changed.urdf", text);
  }
  fs::path dir_;
};

std::string message_of(const RobotSpec& spec, const RobotKeys& keys) {
  try {
    make_robot(spec, keys);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST_F(Files, UrdfFileSpecTellsAUrdfFromAScenarioByItsFirstCharacter) {
  const std::optional<RobotSpec> urdf = urdf_file_spec(kPlanar);
  ASSERT_TRUE(urdf);
  EXPECT_EQ(urdf->type, "urdf");
  EXPECT_EQ(urdf->file, kPlanar);
  EXPECT_EQ(urdf->task, TaskKind::kPose);
  EXPECT_EQ(urdf->gravity, urdf_default_gravity());
  EXPECT_TRUE(urdf->base.empty() && urdf->tip.empty());
  // a byte order mark and blanks before the '<'
  EXPECT_TRUE(urdf_file_spec(write("bom.urdf", "\xEF\xBB\xBF \n\t<robot name=\"x\"/>")));
  EXPECT_FALSE(urdf_file_spec(write("scenario.yaml", "name: x\n")));
  EXPECT_FALSE(urdf_file_spec(write("empty.txt", "")));
  EXPECT_FALSE(urdf_file_spec(write("blank.txt", " \n\n")));
  try {
    urdf_file_spec("/nonexistent/arm.urdf");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "/nonexistent/arm.urdf: expected a URDF or scenario file, found no readable file");
  }
}

TEST_F(Files, MakeRobotNamesTheKeysItIsGivenAndStartsWithTheFile) {
  RobotSpec spec = *urdf_file_spec(kPlanar);
  spec.base = "link2";
  spec.tip = "link1";
  const RobotKeys options{.robot = "", .file = "", .base = "--base", .tip = "--tip"};
  EXPECT_EQ(message_of(spec, options),
            kPlanar + ": --base: expected an ancestor of --tip 'link1', found 'link2' (the tip's "
                      "root is 'base')");
  // the scenario's keys by default, as make_robot(spec) says it
  EXPECT_EQ(message_of(spec, RobotKeys{}),
            kPlanar + ": robot.base: expected an ancestor of robot.tip 'link1', found 'link2' "
                      "(the tip's root is 'base')");
  spec.base = "bse";
  spec.tip = "tool";
  EXPECT_EQ(message_of(spec, options),
            kPlanar + ": --base: expected one of the URDF's links (base, link1, link2, tool), "
                      "found 'bse'");
  // SerialChain's messages (no file of their own) get the file, without the robot's key
  spec = *urdf_file_spec(planar_with("<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 0\"/>"));
  spec.base = "base";
  spec.tip = "tool";
  EXPECT_EQ(message_of(spec, options),
            spec.file + ": joint joint1: expected a nonzero axis, found a zero one");
  EXPECT_EQ(message_of(spec, RobotKeys{}),
            spec.file + ": robot: joint joint1: expected a nonzero axis, found a zero one");
  try {
    make_robot(spec);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "robot: joint joint1: expected a nonzero axis, found a zero one");
  }
  // a good spec builds the same arm either way
  spec = *urdf_file_spec(kPlanar);
  spec.base = "base";
  spec.tip = "tool";
  EXPECT_EQ(make_robot(spec, options)->dof(), make_robot(spec)->dof());
}

}  // namespace
}  // namespace fuzzyforce
