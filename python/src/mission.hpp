#pragma once
/// A mission file loaded for a script: keys set and read through parameter handles
/// (io::MissionParameters), flown as `simspace run` flies it (io::fly_mission).

#include <memory>
#include <shared_mutex>
#include <string>
#include <string_view>
#include <vector>

#include "simspace/io/config_node.hpp"
#include "simspace/io/mission_flight.hpp"
#include "simspace/io/mission_parameters.hpp"
#include "simspace/sim/mission.hpp"

namespace simspace::python {

/// A flight and the mission it flew.
struct Flight {
  std::shared_ptr<const sim::MissionConfig> mission;
  io::MissionFlight flight;
  bool range_safety = false;  ///< whether the mission asked for a range-safety pass
};

class Mission {
 public:
  /// Reads and builds the mission file `file` (InputError naming file, line and key).
  explicit Mission(std::string file);

  /// Sets the numeric key `key` (a dotted path such as "launch.azimuth") to `value_si` [SI].
  void set(const std::string& key, double value_si);
  /// Sets `key` from a quantity's text ("140 deg"), checked against the key's dimension.
  void set(const std::string& key, std::string_view text);
  /// The value of numeric key `key` now [SI].
  double get(const std::string& key);
  /// The keys set or read so far, in that order.
  std::vector<std::string> keys() const;
  const std::string& file() const noexcept { return file_; }

  /// Flies the mission with the values set, in `dof` degrees of freedom (3 or 6; 0: as the
  /// file says). Touches no Python object: the caller may release the GIL. Flights of one
  /// Mission may run at once in several threads; a set or get waits for them to end.
  Flight run(int dof) const;

 private:
  /// set(key, value_si) with the lock held.
  void set_locked(const std::string& key, double value_si);
  /// The index of `key` among the handles, resolving it (and building anew) when new.
  std::size_t handle(const std::string& key);
  /// Applies `values` (one per key); keeps the previous values when the mission rejects them.
  void apply(std::vector<double> values);

  std::string file_;
  std::unique_ptr<io::MissionParameters> parameters_;
  std::vector<std::string> keys_;
  std::vector<double> values_;  ///< [SI], one per key
  /// Shared by flights, exclusive for the changes of set and the handles get may add.
  mutable std::shared_mutex mutex_;
};

}  // namespace simspace::python
