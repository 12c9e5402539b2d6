#include "simspace/dynamics/wind_block.hpp"

#include <utility>

#include "simspace/flow/access.hpp"

namespace simspace::dynamics {

WindBlock::WindBlock(const FlightVariables& v, std::shared_ptr<const env::Wind> wind)
    : Block("wind"), v_(v), wind_(std::move(wind)) {
  declare_read(v.altitude);
  declare_write(v.wind_ned);
}

void WindBlock::do_evaluate(double t_s, flow::Workspace& ws) const {
  flow::put3(ws, v_.wind_ned) =
      wind_ ? wind_->velocity_ned_m_s(ws.scalar(v_.altitude), t_s) : Vec3::Zero();
}

}  // namespace simspace::dynamics
