#pragma once
/// The vehicle-sizing study of a problem file's `staging:` section (docs/optimization.md,
/// "Problem files: staging"): reading the section into a hste::SizingStudy and writing what
/// hste::run_sizing_study computed (level 1 of the SIMSPACE II paper, §3.1: analytic staging,
/// and with a `trajectory` the HSTE trajectory and the discrete-step sizing; level 2, §3.2,
/// eq. 49-56: staging with losses iterated with the HSTE trajectory). `simspace optimize`
/// reads, runs and writes.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>

#include "simspace/hste/sizing_study.hpp"
#include "simspace/io/config_node.hpp"

namespace simspace::io {

/// Reads a problem file's `staging:` section into a study at optimisation level `level`
/// (analytic staging, and, if `staging.trajectory` is given, the HSTE trajectory and its
/// sizing or, at level 2, the staging with losses). Marks the keys it reads; the caller calls
/// root.require_all_used(). Bad input throws InputError (file, line, key).
hste::SizingStudy read_sizing_study(const ConfigNode& staging_section, int level);

/// Writes the outcome of `study` into out_dir (created if needed): `staging.csv` (one row per
/// stage: every StageSizing field, with the losses at level 2, units in the header) and, for a
/// flown trajectory, `sizing_history.csv` (iteration, masses, ...); prints the analytic
/// staging and one progress line per outer iteration to `log`; returns the summary JSON
/// (status, message, stages, lift-off mass, ...).
nlohmann::json write_sizing_study(const hste::SizingStudy& study,
                                  const hste::SizingStudyResult& result,
                                  const std::filesystem::path& out_dir, std::ostream& log);

}  // namespace simspace::io
