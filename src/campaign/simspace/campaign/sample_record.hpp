#pragma once
/// One sample's row of samples.csv: its index, its dispersed inputs, its outputs (both in
/// their written units), its status and a message. Numbers are written as the shortest text
/// that reads back as the same double, so that a row read back (a resumed campaign's, another
/// process's) is bit for bit the row that was written.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "simspace/campaign/campaign.hpp"

namespace simspace::campaign {

/// What became of a sample (docs/montecarlo.md, "samples.csv").
enum class SampleStatus {
  ok,              ///< completed its mission within every limit
  limit_violated,  ///< completed, but an output is outside its limit (or not finite)
  incomplete,      ///< flown, but stopped before the mission's end (ground impact, max time)
  failed,          ///< a numerical failure, or the mission rejected the dispersed values
};

std::string to_string(SampleStatus status);
/// The status of its text; nullopt for any other text.
std::optional<SampleStatus> status_from_string(std::string_view text);

struct SampleRecord {
  std::uint64_t index = 0;
  std::vector<double> inputs;   ///< the dispersed keys' values, in Dispersion::unit
  std::vector<double> outputs;  ///< the outputs, in Output::unit (NaN where not computed)
  SampleStatus status = SampleStatus::ok;
  std::string message;  ///< why it failed or stopped; "" when ok
};

/// The header line: `sample`, each dispersion as "name [unit]", each output as
/// "name [unit]", `status`, `message` (with its newline).
std::string csv_header(const Campaign& campaign);

/// The row of `record` (with its newline); the message is quoted, its quotes and line breaks
/// replaced by ' and spaces.
std::string csv_line(const SampleRecord& record);

/// The record of a row written by csv_line (without its newline) with `inputs` and `outputs`
/// values; nullopt when the row is not such a row.
std::optional<SampleRecord> parse_csv_line(std::string_view line, std::size_t inputs,
                                           std::size_t outputs);

}  // namespace simspace::campaign
