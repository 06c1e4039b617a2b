#pragma once
// A URDF chain as MuJoCo imports it (mj_loadXML reads URDF itself), shared by
// tests/model/urdf_mujoco_check.cpp (which proves it equal to SerialChain) and the 6- and
// 7-joint MuJoCo rows of the benchmarks (bench/mujoco_bench.cpp).
//
// The URDF gets `<mujoco><compiler discardvisual="true" fusestatic=".."/></mujoco>` inside
// <robot>. With fusestatic="false" every link stays a body (the checks need the tip link's
// body); with "true" (MuJoCo's default for URDF) the links without a joint are fused into
// their parents, the fewest bodies MuJoCo can run the chain on (the benchmarks).

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <system_error>

#include "fuzzyforce/model/serial_chain.hpp"
#include "support/mujoco_arm.hpp"

namespace fuzzyforce::testing {

/// The URDF with MuJoCo's compiler section as the first element of <robot>.
inline std::string with_mujoco_section(const std::string& xml, bool fusestatic) {
  const auto robot = xml.find("<robot");
  if (robot == std::string::npos) return xml;
  const auto end = xml.find('>', robot);
  if (end == std::string::npos) return xml;
  std::string out = xml;
  out.insert(end + 1, std::string("\n  <mujoco><compiler discardvisual=\"true\" fusestatic=\"") +
                          (fusestatic ? "true" : "false") + "\"/></mujoco>");
  return out;
}

/// MuJoCo's model of an XML text (URDF or MJCF) named `name`, through a virtual file system.
/// Returns nullptr with `error` set when MuJoCo refuses it.
inline MjModelPtr load_xml_text(const std::string& text, const char* name, std::string& error) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(text.size())) != 0) {
    error = "mj_makeEmptyFileVFS failed";
    return nullptr;
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], text.data(), text.size());
  std::array<char, 1024> err{};
  MjModelPtr m(mj_loadXML(name, vfs.get(), err.data(), static_cast<int>(err.size())));
  mj_deleteVFS(vfs.get());
  if (!m) error = std::string("mj_loadXML: ") + err.data();
  return m;
}

/// MuJoCo's model of a URDF text (see the header for `fusestatic`). Returns nullptr with `error`
/// set when MuJoCo refuses it.
inline MjModelPtr load_urdf(const std::string& xml, bool fusestatic, std::string& error) {
  return load_xml_text(with_mujoco_section(xml, fusestatic), "chain.urdf", error);
}

/// MuJoCo's model of a URDF text with static bodies fused (MuJoCo's default) and one site,
/// `site`, on the body that joint `joint` moves, at `X` in that body's frame (the body frame of
/// a URDF link is its joint's frame). Returns nullptr with `error` set on failure.
///
/// MuJoCo 2.2.2 reads no sites from a URDF and cannot add one to a compiled model, so the model
/// is written out as MJCF (mj_saveLastXML), the site added to the body's element and the MJCF
/// compiled again. That MJCF holds 6 significant digits, so every number of the bodies and
/// joints that the kinematics and dynamics read (body poses, inertial frames, masses, principal
/// moments, joint anchors and axes) is then copied back from the URDF's own compile: the result
/// is MuJoCo's import of the URDF, bit for bit, plus the site.
///
/// `body_extra` and `world_extra` are MJCF elements added after the site on that body and at the
/// start of <worldbody> (the benchmarks' tool sphere and workpiece plane, say). They must not
/// add bodies, joints or sites; geoms added to a body with an <inertial> (every body MuJoCo
/// writes for a URDF link with one) do not change its mass or inertia.
inline MjModelPtr load_urdf_with_site(const std::string& xml, const std::string& joint,
                                      const Transform& X, const std::string& site,
                                      std::string& error, const std::string& body_extra = "",
                                      const std::string& world_extra = "") {
  const MjModelPtr urdf = load_urdf(xml, true, error);
  if (!urdf) return nullptr;
  const int jnt = mj_name2id(urdf.get(), mjOBJ_JOINT, joint.c_str());
  const char* body = jnt < 0 ? nullptr : mj_id2name(urdf.get(), mjOBJ_BODY, urdf->jnt_bodyid[jnt]);
  if (body == nullptr) {
    error = "no joint " + joint + " on a named body in MuJoCo's model";
    return nullptr;
  }

  // the compiled model as MJCF text
  std::error_code ec;
  const std::filesystem::path file = std::filesystem::temp_directory_path(ec) /
                                     ("ff_urdf_site_" + std::to_string(::getpid()) + ".xml");
  std::array<char, 1024> err{};
  if (ec ||
      mj_saveLastXML(file.c_str(), urdf.get(), err.data(), static_cast<int>(err.size())) != 1) {
    error = std::string("mj_saveLastXML: ") + err.data();
    return nullptr;
  }
  std::string mjcf;
  {
    std::ifstream in(file);
    std::stringstream ss;
    ss << in.rdbuf();
    mjcf = ss.str();
  }
  std::filesystem::remove(file, ec);

  // the site as the body's first child (the body holds the joint: its element is never empty)
  const std::string open = "<body name=\"" + std::string(body) + "\"";
  const auto at = mjcf.find(open);
  const auto end = at == std::string::npos ? at : mjcf.find('>', at);
  if (end == std::string::npos) {
    error = "no body " + std::string(body) + " in the MJCF MuJoCo wrote";
    return nullptr;
  }
  const Eigen::Quaterniond qs(X.R);
  std::ostringstream s;
  s << std::setprecision(17) << "<site name=\"" << site << "\" pos=\"" << X.t.x() << ' ' << X.t.y()
    << ' ' << X.t.z() << "\" quat=\"" << qs.w() << ' ' << qs.x() << ' ' << qs.y() << ' ' << qs.z()
    << "\"/>" << body_extra;
  mjcf.insert(end + 1, s.str());
  if (!world_extra.empty()) {
    const auto world = mjcf.find("<worldbody>");
    if (world == std::string::npos) {
      error = "no <worldbody> in the MJCF MuJoCo wrote";
      return nullptr;
    }
    mjcf.insert(world + std::string("<worldbody>").size(), world_extra);
  }
  MjModelPtr m = load_xml_text(mjcf, "chain.xml", error);
  if (!m) return nullptr;

  // the same bodies and joints, in the same order; then the URDF compile's numbers
  bool same = m->nbody == urdf->nbody && m->njnt == urdf->njnt && m->nq == urdf->nq &&
              m->nv == urdf->nv && m->nsite == 1;
  for (int b = 0; same && b < m->nbody; ++b) {
    const char* a = mj_id2name(m.get(), mjOBJ_BODY, b);
    const char* u = mj_id2name(urdf.get(), mjOBJ_BODY, b);
    same = (a == nullptr) == (u == nullptr) && (a == nullptr || std::strcmp(a, u) == 0) &&
           m->body_parentid[b] == urdf->body_parentid[b];
  }
  for (int j = 0; same && j < m->njnt; ++j) {
    same = m->jnt_type[j] == urdf->jnt_type[j] && m->jnt_bodyid[j] == urdf->jnt_bodyid[j];
  }
  if (!same) {
    error = "the MJCF MuJoCo wrote compiles to other bodies or joints";
    return nullptr;
  }
  const auto copy = [](auto* to, const auto* from, int n) { std::copy(from, from + n, to); };
  copy(m->body_pos, urdf->body_pos, 3 * m->nbody);
  copy(m->body_quat, urdf->body_quat, 4 * m->nbody);
  copy(m->body_ipos, urdf->body_ipos, 3 * m->nbody);
  copy(m->body_iquat, urdf->body_iquat, 4 * m->nbody);
  copy(m->body_mass, urdf->body_mass, m->nbody);
  copy(m->body_subtreemass, urdf->body_subtreemass, m->nbody);
  copy(m->body_inertia, urdf->body_inertia, 3 * m->nbody);
  copy(m->body_sameframe, urdf->body_sameframe, m->nbody);
  copy(m->jnt_pos, urdf->jnt_pos, 3 * m->njnt);
  copy(m->jnt_axis, urdf->jnt_axis, 3 * m->njnt);
  copy(m->qpos0, urdf->qpos0, m->nq);
  copy(m->dof_armature, urdf->dof_armature, m->nv);
  copy(m->dof_damping, urdf->dof_damping, m->nv);
  return m;
}

}  // namespace fuzzyforce::testing
