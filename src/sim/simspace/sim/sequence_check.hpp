#pragma once
/// A static walk of a mission's discrete sequence (paper §2.6): the ignitions, cut-offs and
/// jettisons of its phases in order, and the end conditions each phase can reach, checked
/// before anything is flown, so that `simspace check` finds what a run would only meet later.

#include <cstddef>
#include <string>
#include <vector>

#include "simspace/sim/mission.hpp"

namespace simspace::sim {

/// One entry of a phase that the sequence makes wrong.
struct SequenceFault {
  std::size_t phase = 0;  ///< index into MissionConfig::phases
  std::string key;        ///< the phase's key: "ignite", "cut_off", "jettison" or "end.<kind>"
  std::size_t item = 0;   ///< index in the key's list (ignite, cut_off, jettison), else 0
  std::string message;
};

/// Every fault of `mission`'s sequence, in phase order:
///  - igniting a motor of a jettisoned stage, or fed from a jettisoned tank; igniting a
///    motor that is burning, or a solid motor a second time (a solid cannot be relit);
///  - cutting off a motor that is not burning;
///  - jettisoning a part already jettisoned (in an earlier phase or earlier in the list);
///  - naming a motor or part twice in one list;
///  - a burnout end on a motor that is not burning in that phase;
///  - an explicit guidance looking across (explicit.through) to a phase that is not later, or
///    does not end on its own guidance's cut-off, past a phase between that ends neither on a
///    time in phase nor on a burnout, or from a phase that ends on a cut-off itself;
///  - an end that cannot occur: a mission time at or before the earliest time the phase can
///    start, a Mach or dynamic-pressure end without an atmosphere.
/// "Burning" is what the sequence alone says: ignited and neither cut off nor ended by a
/// burnout end of an earlier phase (a liquid motor whose tank runs dry in flight is not
/// foreseen here; the run stops it).
std::vector<SequenceFault> check_sequence(const MissionConfig& mission);

}  // namespace simspace::sim
