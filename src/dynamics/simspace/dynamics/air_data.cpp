#include "simspace/dynamics/air_data.hpp"

namespace simspace::dynamics {

// The double overloads, compiled once; the equations are the templates of the header.

AirData air_data(const Vec3& v_earth_ned, const Vec3& wind_ned, double density,
                 double speed_of_sound) {
  return air_data<double>(v_earth_ned, wind_ned, density, speed_of_sound);
}

Incidence incidence(const Vec3& v) { return incidence<double>(v); }

}  // namespace simspace::dynamics
