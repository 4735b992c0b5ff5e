#include "solver/ode_system.hpp"

#include <stdexcept>

namespace heavesim {

void OdeSystem::jacobian(double, const double*, const double*, double*) {
  throw std::logic_error("OdeSystem::jacobian called on a system without an analytic Jacobian");
}

}  // namespace heavesim
