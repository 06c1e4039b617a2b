#include <stdexcept>

#include "fuzzyforce/sim/build.hpp"

namespace fuzzyforce {

std::unique_ptr<Controller> make_controller(const ControllerSpec& spec, const RobotModel& nominal,
                                            const ForceTargets& targets) {
  if (spec.type == "impedance") {
    return std::make_unique<ImpedanceController>(nominal, targets, spec.inertia, spec.damping,
                                                 spec.stiffness);
  }
  throw std::invalid_argument("controller.type: expected impedance, got " + spec.type);
}

}  // namespace fuzzyforce
