#pragma once
/// \file mujoco.hpp
/// The MuJoCo plant (`plant: {engine: mujoco}`, docs/plants.md): the scenario's arm, tool,
/// payload, workpiece and contact as a MuJoCo model. The controller, sensors, zero-order hold,
/// disturbances, torque limits and task supervisor stay this library's (sim/simulator.hpp); only
/// the arm's dynamics, the workpiece and the contact come from MuJoCo.
///
///  - the arm: a urdf robot through MuJoCo's own URDF importer (the base-tip chain of the file,
///    its visuals, collisions and joint limits left out as our engine has them), written as MJCF
///    with every number of the import at full precision; the planar 2-link arm as two hinges
///    about z with gravity in the plane;
///  - the tool: a body at the tool frame (with the payload's inertia), a site, and a sphere of
///    radius kMujocoToolRadius; the workpiece's geom is the surface moved inwards by that radius,
///    so that MuJoCo's signed distance is the tool point's (plane, sphere, cylinder as a long
///    capsule; circle and line as the 2-D arm's sphere and plane);
///  - the contact: kelvin_voigt and hunt_crossley as solref/solimp (mujoco_contact_map).

#include <string>

#include "fuzzyforce/sim/spec.hpp"

namespace fuzzyforce {

/// Radius of the sphere at the tool centre point that collides with the workpiece, m.
inline constexpr double kMujocoToolRadius = 1e-3;
/// The constant impedance d of the mapped compliant contact (solimp d d ...): MuJoCo's
/// smallest, mjMINIMP.
inline constexpr double kMujocoImpedance = 1e-4;
/// The impedance of rigid_unilateral on MuJoCo: its largest, mjMAXIMP.
inline constexpr double kMujocoRigidImpedance = 0.9999;

/// solref/solimp of a compliant contact (docs/plants.md, "The contact"): with the impedance d
/// constant and solref in MuJoCo's direct form (negative: stiffness, damping),
///   solref = -(1 - d) A (k, c),  solimp = (d, d, width, 0.5, 2),
/// a steady press gives f = k delta exactly, and a moving contact f = k delta + c delta_dot up to
/// a relative O(d). A is MuJoCo's diagonal approximation of the contact's inverse mass
/// (body_invweight0 of the tool's body). hunt_crossley f = k delta^p (1 + c_hc delta_dot) is its
/// secant at force.desired f_d: delta_d = (f_d / k)^(1/p), k = f_d / delta_d, c = f_d c_hc (exact
/// at f_d only). rigid_unilateral (restitution 0) is MuJoCo's stiffest stable contact at dt:
/// solref = (2 dt, 1) (the smallest time constant its integrator safety takes, critically
/// damped), solimp = (d, d, ...) with d = kMujocoRigidImpedance; a steady press then gives
/// delta = (1 - d) A (2 dt)^2 f. rigid_bilateral (MuJoCo's contact cannot pull) and a
/// restitution > 0 are refused.
struct MujocoContactMap {
  double stiffness = 0.0;  ///< the linear law's k (rigid: the static f / delta), N/m
  double damping = 0.0;    ///< its c (rigid: the equivalent c), N s/m
  double impedance = kMujocoImpedance;
  double solref[2] = {0.0, 0.0};
  double solimp[5] = {kMujocoImpedance, kMujocoImpedance, 0.001, 0.5, 2.0};
};

/// The mapping of `contact` for a tool body of inverse weight `inv_weight` (1/kg), the
/// scenario's desired force `f_desired` (N, hunt_crossley's secant point) and step dt (s).
/// Throws ScenarioError (source `source`) for a contact MuJoCo's plant does not take:
/// rigid_bilateral, a restitution > 0, registered models, friction.
MujocoContactMap mujoco_contact_map(const ContactSpec& contact, double f_desired,
                                    double inv_weight, double dt, const std::string& source);

/// The MJCF text of the scenario's plant (`fuzzyforce mjcf`), the model MuJoCo's plant runs:
/// option (timestep dt, RK4, gravity), the arm, the tool, the workpiece, the contact mapped.
/// Throws ScenarioError (one line naming the key) for what the MuJoCo plant cannot represent.
std::string mujoco_scene(const Scenario& scenario);

}  // namespace fuzzyforce
