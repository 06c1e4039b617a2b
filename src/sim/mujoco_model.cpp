// The MuJoCo model of a scenario (sim/mujoco.hpp, docs/plants.md): the arm (MuJoCo's URDF import
// of the base-tip chain, or the planar 2-link arm), the tool body with its payload and sphere,
// the workpiece geom and the contact's solref/solimp, as MJCF text compiled by MuJoCo.
#include <fmt/format.h>
#include <mujoco/mujoco.h>
#include <tinyxml2.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/model/urdf.hpp"
#include "fuzzyforce/sim/mujoco.hpp"
#include "mujoco_plant.hpp"

namespace fuzzyforce {

namespace {

namespace xml = tinyxml2;

// MuJoCo's parser and compiler keep the last model's XML in a global (mj_saveLastXML): one
// load-and-save at a time
std::mutex& mujoco_mutex() {
  static std::mutex m;
  return m;
}

[[noreturn]] void refuse(const Scenario& sc, const std::string& what) {
  throw ScenarioError(fmt::format("{}: {}", sc.source, what));
}

std::string num(double v) { return fmt::format("{:.17g}", v); }
std::string vec3(const double* v) { return num(v[0]) + " " + num(v[1]) + " " + num(v[2]); }
std::string vec3(const Eigen::Vector3d& v) { return vec3(v.data()); }
std::string quat(const double* q) {
  return num(q[0]) + " " + num(q[1]) + " " + num(q[2]) + " " + num(q[3]);
}

// the model of an XML text through a virtual file (nullptr with `error` on failure); the caller
// holds mujoco_mutex()
mjModel* load_text(const std::string& text, const char* name, std::string& error) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  if (mj_makeEmptyFileVFS(&vfs, name, static_cast<int>(text.size())) != 0) {
    error = "mj_makeEmptyFileVFS failed";
    return nullptr;
  }
  std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, name)], text.data(), text.size());
  std::array<char, 1024> err{};
  mjModel* m = mj_loadXML(name, &vfs, err.data(), static_cast<int>(err.size()));
  mj_deleteVFS(&vfs);
  if (m == nullptr) error = err.data();
  return m;
}

// the MJCF of the last model MuJoCo compiled (the caller holds mujoco_mutex())
std::string save_last(const mjModel* m, std::string& error) {
  static std::atomic<int> counter{0};
  std::error_code ec;
  const std::filesystem::path file =
      std::filesystem::temp_directory_path(ec) /
      fmt::format("fuzzyforce_mjcf_{}_{}.xml", ::getpid(), counter++);
  std::array<char, 1024> err{};
  if (ec || mj_saveLastXML(file.c_str(), m, err.data(), static_cast<int>(err.size())) != 1) {
    error = std::string("mj_saveLastXML: ") + err.data();
    return {};
  }
  std::stringstream ss;
  ss << std::ifstream(file).rdbuf();
  std::filesystem::remove(file, ec);
  return ss.str();
}

xml::XMLElement* find_body(xml::XMLElement* root, const char* name) {
  for (xml::XMLElement* b = root->FirstChildElement("body"); b;
       b = b->NextSiblingElement("body")) {
    const char* n = b->Attribute("name");
    if (n && std::strcmp(n, name) == 0) return b;
    if (xml::XMLElement* in = find_body(b, name)) return in;
  }
  return nullptr;
}

// a link's inertial as MJCF takes it without diagonalising: principal frame and moments
struct Principal {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  Eigen::Quaterniond quat = Eigen::Quaterniond::Identity();
  double mass = 0.0;
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();
};
using Inertials = std::map<std::string, Principal>;

double attr(const xml::XMLElement* e, const char* name) {
  return e ? e->DoubleAttribute(name, 0.0) : 0.0;
}

Eigen::Vector3d triple(const xml::XMLElement* e, const char* name) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (const char* text = e ? e->Attribute(name) : nullptr) {
    std::istringstream in(text);
    in >> v[0] >> v[1] >> v[2];
  }
  return v;
}

// MuJoCo 2.2.2 diagonalises a URDF tensor with a Jacobi iteration that stops at a rotation of
// 1.4e-6 rad (tests/model/urdf_mujoco_check.cpp): the tensor is decomposed here exactly instead
// (Eigen), so that MuJoCo's arm has the URDF's inertia as our engine does
void add_inertial(const xml::XMLElement* link, Inertials& out) {
  const xml::XMLElement* in = link->FirstChildElement("inertial");
  if (in == nullptr) return;
  const xml::XMLElement* o = in->FirstChildElement("origin");
  const xml::XMLElement* t = in->FirstChildElement("inertia");
  Eigen::Matrix3d I;
  I << attr(t, "ixx"), attr(t, "ixy"), attr(t, "ixz"), attr(t, "ixy"), attr(t, "iyy"),
      attr(t, "iyz"), attr(t, "ixz"), attr(t, "iyz"), attr(t, "izz");
  if (I.isZero(0.0)) return;  // MuJoCo's own treatment of a point mass
  const Eigen::Vector3d rpy = triple(o, "rpy");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
  Eigen::Matrix3d V = es.eigenvectors();
  if (V.determinant() < 0.0) V.col(0) = -V.col(0);
  Principal p;
  p.pos = triple(o, "xyz");
  p.quat = Eigen::Quaterniond(rpy_rotation(rpy[0], rpy[1], rpy[2]) * V).normalized();
  p.mass = attr(in->FirstChildElement("mass"), "value");
  p.moments = es.eigenvalues();
  out[link->Attribute("name")] = p;
}

// The URDF text of the scenario's base-tip chain, as our engine has it: only the path's links
// and joints (the base the root), no visual or collision geometry, no joint position limits
// (our engine does not enforce them), <dynamics> only with plant.joint_dynamics: urdf. The
// links' inertials go to `inertials`.
std::string chain_urdf(const Scenario& sc, const RobotSpec& r, Inertials& inertials) {
  xml::XMLDocument doc;
  if (doc.LoadFile(r.file.c_str()) != xml::XML_SUCCESS) {
    refuse(sc, fmt::format("plant.engine: mujoco: cannot read the URDF '{}' ({})", r.file,
                           doc.ErrorStr()));
  }
  xml::XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) refuse(sc, fmt::format("plant.engine: mujoco: no <robot> in '{}'", r.file));
  // the path, from the tip up
  std::set<std::string> links{r.tip}, joints;
  for (std::string link = r.tip; link != r.base;) {
    xml::XMLElement* up = nullptr;
    for (xml::XMLElement* j = robot->FirstChildElement("joint"); j && !up;
         j = j->NextSiblingElement("joint")) {
      const xml::XMLElement* c = j->FirstChildElement("child");
      if (c && c->Attribute("link") && link == c->Attribute("link")) up = j;
    }
    const xml::XMLElement* p = up ? up->FirstChildElement("parent") : nullptr;
    if (!p || !p->Attribute("link") || !up->Attribute("name")) {
      refuse(sc, fmt::format("plant.engine: mujoco: no joint into link '{}' in '{}'", link, r.file));
    }
    joints.insert(up->Attribute("name"));
    link = p->Attribute("link");
    links.insert(link);
  }
  for (xml::XMLElement* e = robot->FirstChildElement(); e;) {
    xml::XMLElement* next = e->NextSiblingElement();
    const std::string tag = e->Name();
    const char* name = e->Attribute("name");
    const bool keep = (tag == "link" && name && links.count(name)) ||
                      (tag == "joint" && name && joints.count(name));
    if (!keep) {
      robot->DeleteChild(e);
    } else if (tag == "link") {
      add_inertial(e, inertials);
      while (xml::XMLElement* v = e->FirstChildElement("visual")) e->DeleteChild(v);
      while (xml::XMLElement* c = e->FirstChildElement("collision")) e->DeleteChild(c);
    } else {
      if (xml::XMLElement* l = e->FirstChildElement("limit")) {
        l->DeleteAttribute("lower");
        l->DeleteAttribute("upper");
      }
      if (!r.joint_dynamics) {
        while (xml::XMLElement* d = e->FirstChildElement("dynamics")) e->DeleteChild(d);
      }
      if (const char* type = e->Attribute("type"); type && std::strcmp(type, "revolute") == 0) {
        e->SetAttribute("type", "continuous");  // no range: MuJoCo's hinge then has no limit
      }
    }
    e = next;
  }
  xml::XMLElement* mj = doc.NewElement("mujoco");
  xml::XMLElement* compiler = doc.NewElement("compiler");
  compiler->SetAttribute("discardvisual", "true");
  compiler->SetAttribute("fusestatic", "false");
  compiler->SetAttribute("balanceinertia", "false");
  mj->InsertEndChild(compiler);
  robot->InsertFirstChild(mj);
  xml::XMLPrinter out;
  doc.Print(&out);
  return out.CStr();
}

// Every number of the import the dynamics read, at full precision (mj_saveLastXML writes 6
// significant digits): body and inertial frames, masses, principal moments, joint anchors, axes,
// damping, friction loss, armature.
void full_precision(xml::XMLElement* body, const mjModel* m, const Inertials& inertials) {
  for (xml::XMLElement* b = body->FirstChildElement("body"); b; b = b->NextSiblingElement("body")) {
    const char* name = b->Attribute("name");
    const int id = name ? mj_name2id(m, mjOBJ_BODY, name) : -1;
    if (id > 0) {
      b->SetAttribute("pos", vec3(m->body_pos + 3 * id).c_str());
      b->SetAttribute("quat", quat(m->body_quat + 4 * id).c_str());
      b->DeleteAttribute("euler");
      b->DeleteAttribute("axisangle");
      if (xml::XMLElement* in = b->FirstChildElement("inertial")) {
        const auto exact = inertials.find(name);
        if (exact != inertials.end()) {
          const Principal& p = exact->second;
          const double qq[4] = {p.quat.w(), p.quat.x(), p.quat.y(), p.quat.z()};
          in->SetAttribute("pos", vec3(p.pos).c_str());
          in->SetAttribute("quat", quat(qq).c_str());
          in->SetAttribute("mass", num(p.mass).c_str());
          in->SetAttribute("diaginertia", vec3(p.moments).c_str());
        } else {
          in->SetAttribute("pos", vec3(m->body_ipos + 3 * id).c_str());
          in->SetAttribute("quat", quat(m->body_iquat + 4 * id).c_str());
          in->SetAttribute("mass", num(m->body_mass[id]).c_str());
          in->SetAttribute("diaginertia", vec3(m->body_inertia + 3 * id).c_str());
        }
        in->DeleteAttribute("fullinertia");
      }
      for (xml::XMLElement* j = b->FirstChildElement("joint"); j;
           j = j->NextSiblingElement("joint")) {
        const char* jn = j->Attribute("name");
        const int jid = jn ? mj_name2id(m, mjOBJ_JOINT, jn) : -1;
        if (jid < 0) continue;
        const int dof = m->jnt_dofadr[jid];
        j->SetAttribute("pos", vec3(m->jnt_pos + 3 * jid).c_str());
        j->SetAttribute("axis", vec3(m->jnt_axis + 3 * jid).c_str());
        j->SetAttribute("damping", num(m->dof_damping[dof]).c_str());
        j->SetAttribute("frictionloss", num(m->dof_frictionloss[dof]).c_str());
        j->SetAttribute("armature", num(m->dof_armature[dof]).c_str());
      }
    }
    full_precision(b, m, inertials);
  }
}

// The arm of a urdf robot: MuJoCo's import of the chain, as MJCF
std::string urdf_arm(const Scenario& sc, const RobotSpec& r) {
  std::lock_guard<std::mutex> lock(mujoco_mutex());
  std::string error;
  Inertials inertials;
  mjModel* m = load_text(chain_urdf(sc, r, inertials), "chain.urdf", error);
  if (m == nullptr) {
    refuse(sc, fmt::format("plant.engine: mujoco: MuJoCo's URDF importer refuses '{}': {}",
                           r.file, error));
  }
  std::string mjcf = save_last(m, error);
  xml::XMLDocument doc;
  if (mjcf.empty() || doc.Parse(mjcf.c_str()) != xml::XML_SUCCESS) {
    mj_deleteModel(m);
    refuse(sc, fmt::format("plant.engine: mujoco: cannot write MuJoCo's import of '{}' as MJCF: {}",
                           r.file, error));
  }
  xml::XMLElement* world = doc.RootElement()->FirstChildElement("worldbody");
  if (world) full_precision(world, m, inertials);
  mj_deleteModel(m);
  xml::XMLPrinter out;
  doc.Print(&out);
  return out.CStr();
}

// the planar 2-link arm: two hinges about z, gravity in the plane; MuJoCo's inertia needs all
// three principal moments, the in-plane ones (never excited by a motion about z) 0.6 Izz
std::string planar_arm(const RobotSpec& r) {
  auto link = [](double lc, double m, double izz) {
    const double in_plane = std::max(0.6 * izz, 1e-9);
    return fmt::format("<inertial pos=\"{} 0 0\" mass=\"{}\" diaginertia=\"{} {} {}\"/>", num(lc),
                       num(m), num(in_plane), num(in_plane), num(std::max(izz, 1e-12)));
  };
  const auto& l = r.link_lengths;
  return fmt::format(
      "<mujoco model=\"planar_2link\">\n<compiler angle=\"radian\"/>\n<worldbody>\n"
      "<body name=\"link1\">\n"
      "<joint name=\"q1\" type=\"hinge\" axis=\"0 0 1\"/>\n{}\n"
      "<body name=\"link2\" pos=\"{} 0 0\">\n"
      "<joint name=\"q2\" type=\"hinge\" axis=\"0 0 1\"/>\n{}\n"
      "</body>\n</body>\n</worldbody>\n</mujoco>\n",
      link(r.com.at(0), r.masses.at(0), r.inertias.at(0)), num(l.at(0)),
      link(r.com.at(1), r.masses.at(1), r.inertias.at(1)));
}

Eigen::Vector3d unit3(const std::vector<double>& v) {
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < v.size() && i < 3; ++i) u[static_cast<int>(i)] = v[i];
  return u.normalized();
}

Eigen::Vector3d point3(const std::vector<double>& v) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < v.size() && i < 3; ++i) p[static_cast<int>(i)] = v[i];
  return p;
}

// the workpiece: the surface moved inwards by the tool's radius (so that MuJoCo's distance
// between the tool's sphere and it is the tool point's signed distance to the surface)
std::string workpiece(const Scenario& sc, const std::string& contact_attrs) {
  const SurfaceSpec& s = sc.surface;
  const double rho = kMujocoToolRadius;
  const std::string common =
      " contype=\"0\" conaffinity=\"1\" condim=\"1\" priority=\"1\"" + contact_attrs;
  const bool inside = s.solid == Solid::kInside;
  auto convex_only = [&](const char* shape) {
    if (!inside) {
      refuse(sc, fmt::format("surface.solid: outside is not on the mujoco engine: MuJoCo's {} is "
                             "a solid {}, the tool cannot move inside it; use solid: inside",
                             shape, shape));
    }
    if (!(s.radius > rho)) {
      refuse(sc, fmt::format("surface.radius: expected > {} m (the mujoco engine's tool sphere) on "
                             "the mujoco engine, found {}", rho, s.radius));
    }
  };
  if (s.type == "plane" || s.type == "line") {
    const Eigen::Vector3d n = (inside ? 1.0 : -1.0) * unit3(s.normal);
    const Eigen::Vector3d p = point3(s.point) - rho * n;
    return fmt::format("<geom name=\"ff_workpiece\" type=\"plane\" size=\"0 0 1\" pos=\"{}\" "
                       "zaxis=\"{}\"{}/>\n",
                       vec3(p), vec3(n), common);
  }
  if (s.type == "sphere" || s.type == "circle") {
    convex_only("sphere");
    return fmt::format("<geom name=\"ff_workpiece\" type=\"sphere\" size=\"{}\" pos=\"{}\"{}/>\n",
                       num(s.radius - rho), vec3(point3(s.center)), common);
  }
  if (s.type == "cylinder") {
    convex_only("capsule");
    // a capsule 2 x 100 m long: the tool never reaches its caps
    const Eigen::Vector3d a = unit3(s.axis), p = point3(s.point);
    return fmt::format("<geom name=\"ff_workpiece\" type=\"capsule\" size=\"{}\" fromto=\"{} {}\""
                       "{}/>\n",
                       num(s.radius - rho), vec3(p - 100.0 * a), vec3(p + 100.0 * a), common);
  }
  if (s.type == "heightfield" || s.type == "mesh" || s.type == "ellipse") {
    refuse(sc, fmt::format("surface.type: {} is not yet on the mujoco engine (plane, sphere, "
                           "cylinder, circle and line are); use plant.engine: fuzzyforce",
                           s.type));
  }
  refuse(sc, fmt::format("surface.type: {} (a registered surface) has no MuJoCo geom; use "
                         "plant.engine: fuzzyforce", s.type));
}

// the tool body: its frame, the payload's inertia, the sensor site and the sphere
std::string tool_body(const RobotSpec& r, bool planar, const std::string& contact_attrs) {
  std::string pos = "0 0 0", q = "1 0 0 0";
  if (planar) {
    pos = num(r.link_lengths.at(1)) + " 0 0";
  } else {
    pos = vec3(point3(r.tool_xyz));
    const Eigen::Quaterniond qt(rpy_rotation(r.tool_rpy.at(0), r.tool_rpy.at(1), r.tool_rpy.at(2)));
    const double qq[4] = {qt.w(), qt.x(), qt.y(), qt.z()};
    q = quat(qq);
  }
  std::string inertial;
  if (!planar && r.payload) {
    const PayloadSpec& p = *r.payload;
    bool zero = true;
    for (double v : p.inertia) zero = zero && v == 0.0;
    // a point mass: MuJoCo needs positive moments, 1e-12 kg m^2 is below any arm's
    const std::string full =
        zero ? "1e-12 1e-12 1e-12 0 0 0"
             : fmt::format("{} {} {} {} {} {}", num(p.inertia[0]), num(p.inertia[1]),
                           num(p.inertia[2]), num(p.inertia[3]), num(p.inertia[4]),
                           num(p.inertia[5]));
    inertial = fmt::format("<inertial pos=\"{}\" mass=\"{}\" fullinertia=\"{}\"/>",
                           vec3(point3(p.com)), num(p.mass), full);
  }
  return fmt::format(
      "<body name=\"ff_tool\" pos=\"{}\" quat=\"{}\">{}<site name=\"ff_tool\"/>"
      "<geom name=\"ff_tool\" type=\"sphere\" size=\"{}\" density=\"0\" contype=\"1\" "
      "conaffinity=\"0\" condim=\"1\"{}/></body>",
      pos, q, inertial, num(kMujocoToolRadius), contact_attrs);
}

std::string contact_attrs(const MujocoContactMap& c) {
  return fmt::format(" solref=\"{} {}\" solimp=\"{} {} {} {} {}\"", num(c.solref[0]),
                     num(c.solref[1]), num(c.solimp[0]), num(c.solimp[1]), num(c.solimp[2]),
                     num(c.solimp[3]), num(c.solimp[4]));
}

// the scene with the contact attributes `attrs`
std::string scene_text(const Scenario& sc, const std::string& arm, const std::string& attrs) {
  const RobotSpec& r = sc.plant_given ? sc.plant : sc.robot;
  const bool planar = r.type == "planar_2link";
  xml::XMLDocument doc;
  if (doc.Parse(arm.c_str()) != xml::XML_SUCCESS) {
    refuse(sc, std::string("plant.engine: mujoco: the arm's MJCF does not parse: ") +
                   doc.ErrorStr());
  }
  xml::XMLElement* root = doc.RootElement();
  xml::XMLElement* world = root->FirstChildElement("worldbody");
  const std::string tip = planar ? "link2" : r.tip;
  xml::XMLElement* body = world ? find_body(world, tip.c_str()) : nullptr;
  if (body == nullptr) {
    refuse(sc, fmt::format("plant.engine: mujoco: no body '{}' in MuJoCo's import", tip));
  }
  // option first (MJCF's order of sections is free, but one <option> only)
  while (xml::XMLElement* o = root->FirstChildElement("option")) root->DeleteChild(o);
  xml::XMLElement* option = doc.NewElement("option");
  option->SetAttribute("timestep", num(sc.simulation.dt).c_str());
  option->SetAttribute("integrator", "RK4");
  const std::vector<double>& g = r.gravity;
  option->SetAttribute("gravity",
                       fmt::format("{} {} {}", num(g.at(0)), num(g.at(1)),
                                   num(g.size() > 2 ? g[2] : 0.0)).c_str());
  root->InsertFirstChild(option);
  xml::XMLDocument parts;
  const std::string frag = "<x>" + tool_body(r, planar, attrs) + workpiece(sc, attrs) + "</x>";
  parts.Parse(frag.c_str());
  const xml::XMLElement* x = parts.RootElement();
  body->InsertEndChild(x->FirstChildElement("body")->DeepClone(&doc));
  world->InsertFirstChild(x->FirstChildElement("geom")->DeepClone(&doc));
  xml::XMLPrinter out;
  doc.Print(&out);
  return out.CStr();
}

// the scene's MJCF and its compiled model
MujocoScene build(const Scenario& sc) {
  const RobotSpec& r = sc.plant_given ? sc.plant : sc.robot;
  const double dt = sc.simulation.dt;
  mujoco_contact_map(sc.contact, sc.force.desired, 1.0, dt, sc.source);  // refuses, one line
  const std::string arm = r.type == "planar_2link" ? planar_arm(r) : urdf_arm(sc, r);
  // pass 1: MuJoCo's inverse weight of the tool's body (it does not depend on the contact)
  MujocoContactMap map = mujoco_contact_map(sc.contact, sc.force.desired, 1.0, dt, sc.source);
  std::lock_guard<std::mutex> lock(mujoco_mutex());
  std::string error;
  MujocoScene out;
  for (int pass = 0; pass < 2; ++pass) {
    out.xml = scene_text(sc, arm, contact_attrs(map));
    out.model.reset(load_text(out.xml, "scene.xml", error));
    if (!out.model) refuse(sc, "plant.engine: mujoco: MuJoCo refuses the scene: " + error);
    out.tool_geom = mj_name2id(out.model.get(), mjOBJ_GEOM, "ff_tool");
    const int body = out.model->geom_bodyid[out.tool_geom];
    if (pass == 0) {
      map = mujoco_contact_map(sc.contact, sc.force.desired, out.model->body_invweight0[2 * body],
                               dt, sc.source);
    }
  }
  return out;
}

}  // namespace

void MujocoScene::ModelDeleter::operator()(mjModel_* m) const noexcept { mj_deleteModel(m); }

MujocoContactMap mujoco_contact_map(const ContactSpec& c, double f_desired, double inv_weight,
                                    double dt, const std::string& source) {
  auto no = [&](const std::string& why) {
    throw ScenarioError(fmt::format("{}: {}; use plant.engine: fuzzyforce", source, why));
  };
  if (c.model == ContactModelType::kRegistered) {
    no(fmt::format("contact.model: {} (a registered model) has no MuJoCo mapping", c.registered));
  }
  if (c.model == ContactModelType::kRigidBilateral) {
    no("contact.model: rigid_bilateral is not on the mujoco engine: MuJoCo's contact cannot "
       "pull the tool back (use rigid_unilateral, kelvin_voigt or hunt_crossley)");
  }
  if (c.model == ContactModelType::kRigidUnilateral && c.restitution != 0.0) {
    no(fmt::format("contact.restitution: {} is not on the mujoco engine: its rigid contact is "
                   "critically damped (restitution 0); set contact.restitution: 0",
                   c.restitution));
  }
  if (c.friction.coefficient > 0.0) {
    no("contact.friction: not yet on the mujoco engine: MuJoCo 2.2's soft friction rows take "
       "the normal row's damping (it has no solreffriction), so Coulomb's law cannot be mapped "
       "(set contact.friction.coefficient: 0 for the frictionless contact)");
  }
  if (!(std::isfinite(inv_weight) && inv_weight > 0.0)) {
    no(fmt::format("plant.engine: mujoco: the tool's body has no inverse weight ({})", inv_weight));
  }
  MujocoContactMap m;
  if (c.model == ContactModelType::kRigidUnilateral) {
    // MuJoCo's stiffest stable contact at dt: the largest impedance and the smallest time
    // constant its integrator safety allows (2 dt), critically damped; a steady press then sits
    // at delta = (1 - d) A tc^2 f
    const double d = kMujocoRigidImpedance, tc = 2.0 * dt;
    m.impedance = d;
    m.solref[0] = tc;
    m.solref[1] = 1.0;
    for (int i = 0; i < 2; ++i) m.solimp[i] = d;
    m.stiffness = 1.0 / ((1.0 - d) * inv_weight * tc * tc);
    m.damping = 2.0 / ((1.0 - d) * inv_weight * tc);
    return m;
  }
  m.stiffness = c.stiffness;
  m.damping = c.damping;
  if (c.model == ContactModelType::kHuntCrossley) {
    if (!(f_desired > 0.0)) {
      no("force.desired: expected > 0 on the mujoco engine (hunt_crossley's secant point)");
    }
    const double delta = std::pow(f_desired / c.stiffness, 1.0 / c.exponent);
    m.stiffness = f_desired / delta;
    m.damping = f_desired * c.damping;
  }
  if (!(std::isfinite(m.stiffness) && m.stiffness > 0.0 && std::isfinite(m.damping) &&
        m.damping >= 0.0)) {
    no(fmt::format("contact: the mapped stiffness {} N/m and damping {} N s/m must be finite, "
                   "stiffness > 0 and damping >= 0", m.stiffness, m.damping));
  }
  const double d = m.impedance;
  m.solref[0] = -(1.0 - d) * inv_weight * m.stiffness;
  m.solref[1] = -(1.0 - d) * inv_weight * m.damping;
  return m;
}

MujocoScene compile_mujoco_scene(const Scenario& sc) { return build(sc); }

std::string mujoco_scene(const Scenario& sc) { return build(sc).xml; }

}  // namespace fuzzyforce
