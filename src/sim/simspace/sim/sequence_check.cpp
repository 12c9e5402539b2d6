#include "simspace/sim/sequence_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "simspace/core/error.hpp"

namespace simspace::sim {
namespace {

/// Whether a motor burns at a phase start, as far as the sequence alone tells.
enum class Burning { no, yes, maybe };

/// What the walk knows at a phase start: which parts are attached and which motors burn.
class SequenceWalk {
 public:
  explicit SequenceWalk(const MissionConfig& m)
      : m_(m),
        veh_(*m.vehicle),
        stage_on_(veh_.stage_count(), true),
        item_on_(veh_.item_count(), true),
        ignited_(veh_.motor_count(), false),
        burning_(veh_.motor_count(), Burning::no) {}

  std::vector<SequenceFault> walk() {
    for (p_ = 0; p_ < m_.phases.size(); ++p_) {
      const PhaseConfig& phase = m_.phases[p_];
      jettison(phase.jettison);
      cut_off(phase.cut_off);
      ignite(phase.ignite);
      // In-phase events act between the phase's start and its end.
      for (std::size_t k = 0; k < phase.events.size(); ++k) {
        prefix_ = fmt::format("events[{}].", k);
        jettison(phase.events[k].jettison);
        cut_off(phase.events[k].cut_off);
        ignite(phase.events[k].ignite);
      }
      prefix_.clear();
      check_ends(phase);
      check_through(phase);
    }
    return std::move(faults_);
  }

 private:
  void fault(const char* key, std::size_t item, std::string message) {
    faults_.push_back({p_, prefix_ + key, item, std::move(message)});
  }

  /// The index of `name` in the vehicle, or -1 (the loader has already refused unknown names).
  template <typename F>
  static long index_or_none(F&& find) {
    try {
      return static_cast<long>(find());
    } catch (const InputError&) {
      return -1;
    }
  }

  void jettison(const std::vector<std::string>& names) {
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (repeated(names, k, "jettison")) continue;
      vehicle::Vehicle::Part part;
      try {
        part = veh_.part(names[k]);
      } catch (const InputError&) {
        continue;
      }
      std::vector<bool>& on = part.kind == vehicle::Vehicle::Part::Kind::stage ? stage_on_ : item_on_;
      if (!on[part.index]) {
        fault("jettison", k, fmt::format("'{}' was already jettisoned in phase '{}'", names[k],
                                         m_.phases[dropped_in(names[k])].name));
        continue;
      }
      on[part.index] = false;
      dropped_.emplace_back(names[k], p_);
    }
    // Motors of a dropped stage, or fed from its tank, no longer burn.
    for (std::size_t i = 0; i < veh_.motor_count(); ++i) {
      if (!stage_on_[veh_.motor_stage(i)] || !stage_on_[veh_.motor_tank(i)]) {
        burning_[i] = Burning::no;
      }
    }
  }

  std::size_t dropped_in(const std::string& name) const {
    for (const auto& [n, p] : dropped_) {
      if (n == name) return p;
    }
    return p_;
  }

  void cut_off(const std::vector<std::string>& names) {
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (repeated(names, k, "cut_off")) continue;
      const long i = index_or_none([&] { return veh_.motor_index(names[k]); });
      if (i < 0) continue;
      if (burning_[static_cast<std::size_t>(i)] == Burning::no) {
        fault("cut_off", k, fmt::format("motor '{}' is not burning at the start of this phase",
                                        names[k]));
      }
      burning_[static_cast<std::size_t>(i)] = Burning::no;
    }
  }

  void ignite(const std::vector<std::string>& names) {
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (repeated(names, k, "ignite")) continue;
      const long found = index_or_none([&] { return veh_.motor_index(names[k]); });
      if (found < 0) continue;
      const auto i = static_cast<std::size_t>(found);
      if (!stage_on_[veh_.motor_stage(i)]) {
        fault("ignite", k, fmt::format("motor '{}' belongs to stage '{}', already jettisoned",
                                       names[k], veh_.stage(veh_.motor_stage(i)).name));
      } else if (!stage_on_[veh_.motor_tank(i)]) {
        fault("ignite", k, fmt::format("motor '{}' is fed from the tank of stage '{}', already "
                                       "jettisoned", names[k], veh_.stage(veh_.motor_tank(i)).name));
      } else if (burning_[i] == Burning::yes) {
        fault("ignite", k, fmt::format("motor '{}' is already burning", names[k]));
      } else if (ignited_[i] && veh_.motor(i).is_solid()) {
        fault("ignite", k, fmt::format("motor '{}' is a solid motor already ignited in an "
                                       "earlier phase: a solid cannot be relit", names[k]));
      } else {
        ignited_[i] = true;
        burning_[i] = Burning::yes;
      }
    }
  }

  /// A name that appears earlier in the same list.
  bool repeated(const std::vector<std::string>& names, std::size_t k, const char* key) {
    const auto first = std::find(names.begin(), names.end(), names[k]);
    if (first == names.begin() + static_cast<std::ptrdiff_t>(k)) return false;
    fault(key, k, fmt::format("'{}' is listed twice", names[k]));
    return true;
  }

  void check_ends(const PhaseConfig& phase);
  void check_through(const PhaseConfig& phase);

  const MissionConfig& m_;
  const vehicle::Vehicle& veh_;
  std::vector<bool> stage_on_, item_on_, ignited_;
  std::vector<Burning> burning_;
  std::vector<std::pair<std::string, std::size_t>> dropped_;
  std::vector<SequenceFault> faults_;
  std::size_t p_ = 0;
  double earliest_start_s_ = 0.0;  ///< a lower bound of the phase's start time
  std::string prefix_;  ///< "events[k]." while walking an in-phase event's actions
};

void SequenceWalk::check_ends(const PhaseConfig& phase) {
  using K = EndCondition::Kind;
  bool only_times = !phase.end.empty();
  double earliest_end_s = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> burnouts;
  for (const EndCondition& c : phase.end) {
    if (c.kind == K::burnout) {
      const long i = index_or_none([&] { return veh_.motor_index(c.motor); });
      if (i < 0) continue;
      if (burning_[static_cast<std::size_t>(i)] == Burning::no) {
        fault("end.burnout", 0, fmt::format("motor '{}' is not burning in this phase, so its "
                                            "burnout cannot end it", c.motor));
      }
      burnouts.push_back(static_cast<std::size_t>(i));
    } else if (c.kind == K::mission_time && c.value <= earliest_start_s_) {
      fault("end.time", 0, fmt::format("mission time {} s is not after the earliest start of "
                                       "this phase ({} s): the end cannot occur",
                                       c.value, earliest_start_s_));
    } else if (c.kind == K::guidance_cutoff && !phase.explicit_guidance) {
      fault("end.guidance", 0,
            "the phase has no explicit guidance (guidance: {explicit: ...}) to cut its "
            "engines off");
    } else if ((c.kind == K::mach || c.kind == K::dynamic_pressure) &&
               m_.environment.atmosphere == nullptr) {
      fault(c.kind == K::mach ? "end.mach" : "end.dynamic_pressure", 0,
            "there is no atmosphere (environment.atmosphere: none): the end cannot occur");
    }
    if (c.kind == K::mission_time) {
      earliest_end_s = std::min(earliest_end_s, c.value);
    } else if (c.kind == K::phase_time) {
      earliest_end_s = std::min(earliest_end_s, earliest_start_s_ + c.value);
    } else {
      only_times = false;
    }
  }
  // After the phase, a motor whose burnout is its only end has burnt out; one whose burnout is
  // one end of several may have.
  for (std::size_t i : burnouts) {
    burning_[i] = phase.end.size() == 1 ? Burning::no : Burning::maybe;
  }
  // The explicit guidance's cut-off shuts down every motor burning.
  if (ends_on(phase, K::guidance_cutoff)) {
    for (Burning& b : burning_) {
      if (b != Burning::no) b = phase.end.size() == 1 ? Burning::no : Burning::maybe;
    }
  }
  if (only_times) earliest_start_s_ = std::max(earliest_start_s_, earliest_end_s);
}

/// A guidance that looks across later phases (explicit.through): the named phase comes later
/// and ends on its own guidance's cut-off; every phase between ends on a time in phase or a
/// burnout (what the prediction can foresee); this phase does not end on a cut-off itself.
void SequenceWalk::check_through(const PhaseConfig& phase) {
  using K = EndCondition::Kind;
  if (!phase.explicit_guidance || phase.explicit_guidance->through_phase.empty()) return;
  const std::string& name = phase.explicit_guidance->through_phase;
  const char* key = "guidance.explicit.through";
  const std::optional<std::size_t> found = later_phase(m_, p_, name);
  if (!found) {
    fault(key, 0, fmt::format("no later phase is called '{}'", name));
    return;
  }
  const std::size_t q = *found;
  if (ends_on(phase, K::guidance_cutoff)) {
    fault(key, 0, fmt::format("the phase ends on its guidance's cut-off, so the guidance "
                              "cannot go on through phase '{}'", name));
  }
  const PhaseConfig& last = m_.phases[q];
  if (!last.explicit_guidance || !ends_on(last, K::guidance_cutoff)) {
    fault(key, 0, fmt::format("phase '{}' must have an explicit guidance and end on its "
                              "cut-off (end: {{guidance: cutoff}})", name));
  }
  for (std::size_t r = p_ + 1; r < q; ++r) {
    if (!ends_on(m_.phases[r], K::phase_time) && !ends_on(m_.phases[r], K::burnout)) {
      fault(key, 0, fmt::format("phase '{}', between, ends neither on a time in phase nor on "
                                "a burnout: the guidance cannot predict its duration",
                                m_.phases[r].name));
    }
  }
}

}  // namespace

std::vector<SequenceFault> check_sequence(const MissionConfig& mission) {
  return SequenceWalk(mission).walk();
}

}  // namespace simspace::sim
