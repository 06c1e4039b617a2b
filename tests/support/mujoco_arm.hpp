#pragma once
// The paper's arm as MJCF, shared by tests/model/mujoco_check.cpp (which proves it equal to
// Planar2Link) and the MuJoCo rows of the benchmarks (bench/mujoco_bench.cpp): two hinges about
// z, inertia at each centre of mass (in-plane axes 0.6 Izz, at least 1e-9, to satisfy MuJoCo's
// inertia triangle; they never enter a motion about z), a site at the tip, no damping, armature
// or friction loss.
//
// With `contact` set, the tip carries a small sphere and the workpiece is a fixed sphere of
// radius 0.3 m centred at (0.8, -0.4, 0): its section by the plane z = 0 is the paper's circle
// (x - 0.8)^2 + (y + 0.4)^2 = 0.09. The contact is frictionless (condim 1, like the compliant
// normal-only contact of the simulator) with MuJoCo's default soft-constraint parameters.

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "fuzzyforce/model/planar_2link.hpp"

namespace fuzzyforce::testing {

struct MjModelDeleter {
  void operator()(mjModel* m) const noexcept { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const noexcept { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

/// Radius of the sphere at the tip, m.
inline constexpr double kTipRadius = 0.005;

inline std::string mjcf_arm(const Planar2LinkParams& p, bool contact, double timestep) {
  auto inertial = [](double lc, double m, double izz) {
    const double in_plane = std::max(0.6 * izz, 1e-9);
    std::ostringstream s;
    s << std::setprecision(17) << "<inertial pos=\"" << lc << " 0 0\" mass=\"" << m
      << "\" diaginertia=\"" << in_plane << ' ' << in_plane << ' ' << izz << "\"/>";
    return s.str();
  };
  std::ostringstream s;
  s << std::setprecision(17);
  s << "<mujoco model=\"planar_2link\">\n"
    << "  <option timestep=\"" << timestep << "\" integrator=\"RK4\" gravity=\"" << p.gravity[0]
    << ' ' << p.gravity[1] << " 0\"/>\n"
    << "  <worldbody>\n";
  if (contact) {
    s << "    <geom name=\"workpiece\" type=\"sphere\" size=\"0.3\" pos=\"0.8 -0.4 0\""
      << " condim=\"1\"/>\n";
  }
  s << "    <body name=\"link1\">\n"
    << "      <joint name=\"q1\" type=\"hinge\" axis=\"0 0 1\" damping=\"0\" armature=\"0\""
    << " frictionloss=\"0\"/>\n"
    << "      " << inertial(p.lc[0], p.m[0], p.I[0]) << "\n"
    << "      <body name=\"link2\" pos=\"" << p.l[0] << " 0 0\">\n"
    << "        <joint name=\"q2\" type=\"hinge\" axis=\"0 0 1\" damping=\"0\" armature=\"0\""
    << " frictionloss=\"0\"/>\n"
    << "        " << inertial(p.lc[1], p.m[1], p.I[1]) << "\n"
    << "        <site name=\"tip\" pos=\"" << p.l[1] << " 0 0\"/>\n";
  if (contact) {
    s << "        <geom name=\"tool\" type=\"sphere\" size=\"" << kTipRadius << "\" pos=\""
      << p.l[1] << " 0 0\" condim=\"1\"/>\n";
  }
  s << "      </body>\n"
    << "    </body>\n"
    << "  </worldbody>\n"
    << "</mujoco>\n";
  return s.str();
}

/// Compile MJCF text through MuJoCo's virtual file system. Throws std::runtime_error.
inline MjModelPtr load_mjcf(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "planar_2link.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("mj_makeEmptyFileVFS failed");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  std::array<char, 1024> err{};
  MjModelPtr m(mj_loadXML(name, vfs.get(), err.data(), static_cast<int>(err.size())));
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(std::string("mj_loadXML: ") + err.data());
  return m;
}

}  // namespace fuzzyforce::testing
