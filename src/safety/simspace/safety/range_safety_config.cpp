#include "simspace/safety/range_safety_config.hpp"

namespace simspace::safety {

DebrisConfig RangeSafetyConfig::debris_of(const std::string& name) const {
  const auto it = debris.find(name);
  return it != debris.end() ? it->second : DebrisConfig{};
}

}  // namespace simspace::safety
