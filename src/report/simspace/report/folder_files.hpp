#pragma once
/// What the readers of run and campaign folders share: a JSON file read, a double as JSON.

#include <filesystem>
#include <nlohmann/json.hpp>

namespace simspace::report {

/// The JSON in `file`: InputError naming it when it cannot be read or is not JSON.
nlohmann::json read_json_file(const std::filesystem::path& file);

/// `v` as a JSON number, null when it is not finite (JSON has no NaN).
nlohmann::json number_or_null(double v);

}  // namespace simspace::report
