#include "simspace/dynamics/gravity_block.hpp"

#include <utility>

#include "simspace/core/error.hpp"
#include "simspace/flow/access.hpp"

namespace simspace::dynamics {

GravityBlock::GravityBlock(const FlightVariables& v, std::shared_ptr<const env::Gravity> gravity)
    : Block("gravity"), v_(v), gravity_(std::move(gravity)) {
  if (!gravity_) throw InputError("environment.gravity", "missing");
  declare_read(v.r_eci);
  declare_write(v.gravity_eci);
}

void GravityBlock::do_evaluate(double, flow::Workspace& ws) const {
  flow::put3(ws, v_.gravity_eci) = gravity_->acceleration(flow::get3(ws, v_.r_eci));
}

}  // namespace simspace::dynamics
