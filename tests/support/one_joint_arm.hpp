#pragma once
// A URDF arm of one joint whose answers are known in closed form: link `arm` (1 kg, its centre
// 0.25 m out along x) turns about the base z axis on joint `spin`.

#include <string>

namespace fuzzyforce::testing {

/// `joint`: the joint's type attribute, the tag's end and its elements (a limit, dynamics);
/// `after`: more elements before </robot> (a fixed tool link).
inline std::string one_joint_urdf(
    const std::string& joint =
        R"(type="revolute"><limit lower="-3" upper="3" effort="10" velocity="1"/>)",
    const std::string& after = {}) {
  return R"(<robot name="one">
  <link name="base"/>
  <joint name="spin" )" + joint + R"(<parent link="base"/><child link="arm"/><axis xyz="0 0 1"/></joint>
  <link name="arm"><inertial><origin xyz="0.25 0 0"/><mass value="1"/>
    <inertia ixx="0.001" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
)" + after + "</robot>\n";
}

}  // namespace fuzzyforce::testing
