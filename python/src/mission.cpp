#include "mission.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <mutex>
#include <utility>

#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_loader.hpp"

namespace simspace::python {

Mission::Mission(std::string file)
    : file_(std::move(file)),
      parameters_(std::make_unique<io::MissionParameters>(io::load_config(file_),
                                                          std::vector<std::string>{}, file_)) {}

std::size_t Mission::handle(const std::string& key) {
  const auto it = std::find(keys_.begin(), keys_.end(), key);
  if (it != keys_.end()) return static_cast<std::size_t>(it - keys_.begin());
  std::vector<std::string> keys = keys_;
  keys.push_back(key);
  // The tree carries the values applied so far, so the new handles start from them.
  auto parameters = std::make_unique<io::MissionParameters>(parameters_->tree(), keys, file_);
  std::vector<double> values(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) values[i] = parameters->value_si(i);
  parameters->apply(values);
  parameters_ = std::move(parameters);
  keys_ = std::move(keys);
  values_ = std::move(values);
  return keys_.size() - 1;
}

void Mission::apply(std::vector<double> values) {
  parameters_->apply(values);  // throws before anything is kept when the value is rejected
  values_ = std::move(values);
}

void Mission::set(const std::string& key, double value_si) {
  const std::unique_lock lock(mutex_);
  set_locked(key, value_si);
}

void Mission::set_locked(const std::string& key, double value_si) {
  const std::size_t i = handle(key);
  std::vector<double> values = values_;
  values[i] = value_si;
  apply(std::move(values));
}

void Mission::set(const std::string& key, std::string_view text) {
  const std::unique_lock lock(mutex_);
  const std::size_t i = handle(key);
  set_locked(key, parameters_->value_si(i, text));
}

double Mission::get(const std::string& key) {
  const std::unique_lock lock(mutex_);
  return values_[handle(key)];
}

std::vector<std::string> Mission::keys() const {
  const std::shared_lock lock(mutex_);
  return keys_;
}

Flight Mission::run(int dof) const {
  const std::shared_lock lock(mutex_);
  const io::MissionBuild& built = parameters_->build();
  const int built_dof = built.mission->simulation.dof == sim::Dof::six ? 6 : 3;
  if (dof == 0 || dof == built_dof) {
    return Flight{built.mission, io::fly_mission(built), built.range_safety.enabled};
  }
  // As `simspace run --dof` does: the override written into the tree, the mission built from it.
  io::ConfigNode tree = parameters_->tree();
  io::apply_override(tree, fmt::format("simulation.dof={}", dof));
  const io::MissionBuild build = io::build_mission_parts(tree);
  return Flight{build.mission, io::fly_mission(build), build.range_safety.enabled};
}

}  // namespace simspace::python
