#include "simspace/campaign/samples_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "simspace/campaign/sample_flight.hpp"

namespace simspace::campaign {
namespace {

std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void check_row(const SampleRecord& r, const Campaign& c, const SourceLocation& where) {
  if (r.index >= c.samples) {
    throw InputError(where, fmt::format("sample {} is outside this campaign's {} samples", r.index,
                                        c.samples));
  }
  if (sample_inputs(c, r.index) != r.inputs) {
    throw InputError(where, fmt::format("sample {} was drawn with another seed or other "
                                        "dispersions than this campaign's: resume only the "
                                        "campaign that wrote the file",
                                        r.index));
  }
}

}  // namespace

SampleRows read_samples_for_resume(const std::filesystem::path& file, const Campaign& c) {
  SampleRows rows;
  if (!std::filesystem::exists(file)) return rows;
  const std::string text = file_text(file);
  const std::string header = csv_header(c);
  if (text.rfind(header, 0) != 0) {
    throw InputError(SourceLocation{file.string(), 1, ""},
                     "this samples.csv was written by another campaign (its columns differ)");
  }
  std::size_t pos = header.size();
  int line = 2;
  for (; pos < text.size(); ++line) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;  // torn: the row being written when killed
    const std::string_view row(text.data() + pos, end - pos);
    const SourceLocation where{file.string(), line, ""};
    const std::optional<SampleRecord> r =
        parse_csv_line(row, c.dispersions.size(), c.outputs.size());
    if (!r) throw InputError(where, "not a row of this campaign's samples.csv");
    check_row(*r, c, where);
    rows.emplace(r->index, *r);  // a duplicate keeps the first row
    pos = end + 1;
  }
  if (pos < text.size()) std::filesystem::resize_file(file, pos);
  return rows;
}

SamplesWriter::SamplesWriter(const std::filesystem::path& file, const Campaign& campaign,
                             bool append, std::chrono::milliseconds sync_interval)
    : file_(file), interval_(sync_interval), last_sync_(std::chrono::steady_clock::now()) {
  const bool fresh = !append || !std::filesystem::exists(file);
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | (fresh ? O_TRUNC : O_APPEND), 0644);
  if (fd_ < 0) {
    throw std::runtime_error(fmt::format("cannot write {}: {}", file.string(), std::strerror(errno)));
  }
  if (fresh) write(csv_header(campaign));
  sync();
}

SamplesWriter::~SamplesWriter() {
  if (fd_ >= 0) {
    ::fsync(fd_);
    ::close(fd_);
  }
}

void SamplesWriter::write(const std::string& line) {
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      throw std::runtime_error(fmt::format("cannot write {}: {}", file_.string(), std::strerror(errno)));
    }
    done += static_cast<std::size_t>(n);
  }
  if (std::chrono::steady_clock::now() - last_sync_ >= interval_) sync();
}

void SamplesWriter::sync() {
  ::fsync(fd_);
  last_sync_ = std::chrono::steady_clock::now();
}

}  // namespace simspace::campaign
