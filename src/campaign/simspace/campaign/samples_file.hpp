#pragma once
/// samples.csv: written a row at a time as samples finish, flushed to the disk (fsync) at most
/// every `sync_interval` and when closed, so that a campaign killed at any instant keeps every
/// row written before its last sync and at most one torn row after it; read back by a resumed
/// campaign, which drops a torn last row and flies again only the samples it lacks.

#include <chrono>
#include <filesystem>
#include <map>
#include <string>

#include "simspace/campaign/campaign.hpp"
#include "simspace/campaign/sample_record.hpp"

namespace simspace::campaign {

/// The rows of an existing samples.csv, by sample index.
using SampleRows = std::map<std::uint64_t, SampleRecord>;

/// Reads `file` for a resumed campaign: its header must be csv_header(campaign); each complete
/// row (ending in a newline) is parsed, a row without its newline (the one being written when
/// the process was killed) is cut off the file. InputError (naming the file and line) for
/// another campaign's header, a complete row that does not parse, a sample index outside the
/// campaign or a row whose inputs differ from what the campaign draws for that index (the
/// seed or the dispersions changed). A missing file reads as no rows.
SampleRows read_samples_for_resume(const std::filesystem::path& file, const Campaign& campaign);

class SamplesWriter {
 public:
  /// Opens `file` for appending (`append`) or creates it anew with the header.
  SamplesWriter(const std::filesystem::path& file, const Campaign& campaign, bool append,
                std::chrono::milliseconds sync_interval = std::chrono::milliseconds(1000));
  ~SamplesWriter();
  SamplesWriter(const SamplesWriter&) = delete;
  SamplesWriter& operator=(const SamplesWriter&) = delete;

  /// Writes one row (a csv_line) and syncs when the interval has passed since the last sync.
  /// std::runtime_error when the write fails.
  void write(const std::string& line);
  /// Syncs now.
  void sync();

 private:
  std::filesystem::path file_;
  int fd_ = -1;
  std::chrono::milliseconds interval_;
  std::chrono::steady_clock::time_point last_sync_;
};

}  // namespace simspace::campaign
