#pragma once
/// \file reproduce.hpp
/// `fuzzyforce reproduce huang2003`: the paper's Section 4 under every contact model and
/// disturbance direction, the contact-retention margins, the sensitivity to the membership
/// slopes and the target inertia, the figures and report.md with the claims table. Every number
/// in the report is computed here from runs made here.

#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "fuzzyforce/scenario/scenario.hpp"
#include "fuzzyforce/sim/margin.hpp"
#include "fuzzyforce/sim/metrics.hpp"

namespace fuzzyforce {

/// Progress of a study: called with the phase's name ("runs", "margins", ...), the jobs done and
/// the phase's total, once with done = 0 when the phase starts and after every finished job
/// (from the worker threads, one call at a time). Empty: nothing is reported.
using StudyProgress =
    std::function<void(const std::string& phase, std::size_t done, std::size_t total)>;

/// parallel_for over n jobs that reports each finished one to `progress` (may be empty).
void tracked_parallel_for(std::size_t n, int jobs, const StudyProgress& progress,
                          const std::string& phase, const std::function<void(std::size_t)>& fn);

struct ReproduceOptions {
  std::string out_dir;       ///< where runs/, figures and report.md go
  std::string scenario_dir;  ///< folder holding huang2003-impedance.yaml and huang2003-fuzzy.yaml
  int jobs = 0;              ///< worker threads (0: all cores)
  bool figures = true;       ///< run gnuplot
  bool real_arms = true;     ///< the section "On real arms" (report/real_arms.hpp)
  bool html = true;          ///< report.html and the viewer pages of the main runs (view/)
  StudyProgress progress;    ///< empty: quiet
};

/// One environment of the study.
struct ContactVariant {
  std::string key;    ///< short name used in folder names and tables
  std::string label;  ///< for humans
  ContactSpec spec;
};

/// The environments of the claims table (the grid of report/study.hpp): rigid_bilateral,
/// rigid_unilateral and kelvin_voigt at each k_e of huang2003::kKelvinVoigtStiffnesses (damping as
/// in the shipped scenario).
std::vector<ContactVariant> huang2003_contact_variants(const ContactSpec& base);

/// "Kelvin-Voigt 1e4 N/m", "rigid bilateral": an environment as figure titles and headings name
/// it.
std::string contact_title(const ContactVariant& v);

/// The variant whose contact is the shipped scenario's (same model, and same k_e and c_e for
/// Kelvin-Voigt), or nullptr.
const ContactVariant* shipped_variant(const std::vector<ContactVariant>& variants,
                                      const ContactSpec& shipped);

/// The largest gravity torque |G_i(q)| over the reference path r_d(t), 0 <= t <= duration, at the
/// inverse-kinematics poses of the scenario's elbow branch, sampled every output.sample_period, N
/// m.
double max_gravity_torque_on_reference(const Scenario& scenario);

/// Where the reference of the paper's planar task (two axes) starts: x_d(0), and its signed
/// distance to the surface (SurfaceQuery::distance: > 0 inside the solid), m.
struct ReferenceStart {
  double x = 0.0, y = 0.0;
  double distance = 0.0;
};
ReferenceStart reference_start(const Scenario& scenario);

/// The normal direction of a Kelvin-Voigt contact under eq. 7 with fixed d_m, k_m and the exact
/// model. With the penetration delta (= n^T e on the surface) and f_n = k_e delta + c_e
/// delta_dot, the normal row of eq. 7 reads
///   m_m delta_ddot + (d_m + c_e) delta_dot + (k_m + k_e) delta = f_dm - m_m (n^T M_r^-1 n) F,
/// leaving out the tangential coupling and the path's curvature: a mass-spring-damper of its own,
/// driven by the outward pulse F. On a rigid contact delta is held at 0 and the drop is the
/// algebraic m_m (n^T M_r^-1 n) F; here the mode filters the pulse.
struct CompliantNormalMode {
  double w_n = 0.0;         ///< sqrt((k_e + k_m) / m_m), rad/s
  double zeta = 0.0;        ///< (d_m + c_e) / (2 sqrt(m_m (k_e + k_m)))
  double rest_force = 0.0;  ///< f_n at rest, f_dm k_e / (k_e + k_m), N
  double static_drop =
      0.0;                 ///< drop of f_n per N of a pulse held for ever, k_e m_m a / (k_e + k_m)
  double peak_drop = 0.0;  ///< largest drop of f_n per N of the pulse, during or after it
  /// pi / w_d, w_d = w_n sqrt(1 - zeta^2): the first peak of the response to a held pulse
  /// (NaN when zeta >= 1)
  double peak_time = std::numeric_limits<double>::quiet_NaN();
  /// The pulse that brings f_n from rest to 0: rest_force / peak_drop, N.
  double margin() const { return peak_drop > 0.0 ? rest_force / peak_drop : 0.0; }
};

/// The mode of the contact `contact` (Kelvin-Voigt) under the impedance m_m, d_m, k_m for a pulse
/// of `duration` s along the outward normal; `n_Mrinv_n` is n^T M_r^-1 n at the pulse. The peak
/// drop comes from integrating the linear equation above (RK4) until its energy bound shows no
/// larger drop can follow.
CompliantNormalMode compliant_normal_mode(double m_m, double d_m, double k_m,
                                          const ContactSpec& contact, double n_Mrinv_n, double f_dm,
                                          double duration);

/// Outcome of one claim under one environment.
struct ClaimCell {
  bool holds = false;
  std::string evidence;  ///< the measured numbers behind the verdict
};

/// The claims of Section 4 for one environment and one disturbance direction.
struct ClaimsColumn {
  std::string variant;
  std::vector<ClaimCell> cells;  ///< claims 1..5 in order
};

/// Verdicts from the two runs (fixed impedance, fuzzy) of one environment and direction.
/// Criteria (documented in the report): 1 impedance: a separation after the disturbance
/// (min fn after the disturbance <= 0); 2 fuzzy: no time with fn <= 0 over t >= metrics.from;
/// 3 fuzzy RMS force error and RMS position error both below the impedance controller's;
/// 4 fuzzy peak torque within 2x the impedance controller's peak, both finite; 5 the fuzzy d_m
/// range covers at least 10 % of [d_s, d_b].
ClaimsColumn judge_claims(const std::string& variant, const Metrics& impedance,
                          const Metrics& fuzzy, const FuzzySpec& fuzzy_spec);
/// The same, naming the disturbance start in the evidence ("min fn after 2 s"); the overload
/// above says "after the disturbance".
ClaimsColumn judge_claims(const std::string& variant, const Metrics& impedance,
                          const Metrics& fuzzy, const FuzzySpec& fuzzy_spec,
                          double disturbance_start);

/// Names of the five claims, as the report prints them.
const std::vector<std::string>& claim_names();

/// Runs everything and writes the report. Returns the claims table as plain text (for the
/// terminal). Throws ScenarioError for bad scenarios and std::runtime_error for I/O or a
/// missing gnuplot.
std::string reproduce_huang2003(const ReproduceOptions& options);

}  // namespace fuzzyforce
