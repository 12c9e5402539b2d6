#include "simspace/campaign/campaign_runner.hpp"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "simspace/campaign/progress_display.hpp"
#include "simspace/campaign/sample_flight.hpp"
#include "simspace/io/run_outputs.hpp"

namespace simspace::campaign {
namespace {

using Clock = std::chrono::steady_clock;
/// How long the gathering thread waits for a row before it looks for other ranks' messages.
constexpr auto k_poll = std::chrono::milliseconds(2);
/// How long a rank other than 0 gathers rows before it sends them. A message per row (one a
/// millisecond) kept OpenMPI's shared-memory transport busy: both ranks spent as much CPU
/// time again as the flights (measured, docs/performance.md); ten batches a second cost
/// nothing.
constexpr auto k_batch = std::chrono::milliseconds(100);

/// Rows finished by the flying threads, taken by the thread that writes or sends them.
class RowQueue {
 public:
  void push(std::string row) {
    {
      const std::lock_guard lock(mutex_);
      rows_.push_back(std::move(row));
    }
    ready_.notify_one();
  }
  void worker_done(std::exception_ptr error) {
    {
      const std::lock_guard lock(mutex_);
      ++finished_;
      if (error && !error_) error_ = error;
    }
    ready_.notify_one();
  }
  /// Takes the rows queued so far, waiting up to k_poll for one; true while workers run.
  bool take(std::deque<std::string>& out, int workers) {
    std::unique_lock lock(mutex_);
    ready_.wait_for(lock, k_poll, [&] { return !rows_.empty() || finished_ == workers; });
    out.swap(rows_);
    return finished_ < workers || !out.empty();
  }
  std::exception_ptr error() {
    const std::lock_guard lock(mutex_);
    return error_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::string> rows_;
  int finished_ = 0;
  std::exception_ptr error_;
};

/// One flying thread: takes the next of `share` until none is left.
void fly_share(const Campaign& c, const std::vector<std::uint64_t>& share,
               std::atomic<std::size_t>& next, RowQueue& queue) {
  std::exception_ptr error;
  try {
    SampleFlight flight(c);
    for (std::size_t k = next++; k < share.size(); k = next++) {
      queue.push(csv_line(flight.fly(share[k])));
    }
  } catch (...) {
    error = std::current_exception();
  }
  queue.worker_done(error);
}

/// Rank 0: the samples missing from samples.csv (all without --resume), the rows kept, and the
/// writer positioned after them.
std::vector<std::uint64_t> missing_samples(const Campaign& c, const SampleRows& rows) {
  std::vector<std::uint64_t> missing;
  for (std::uint64_t i = 0; i < c.samples; ++i) {
    if (rows.count(i) == 0) missing.push_back(i);
  }
  return missing;
}

nlohmann::json account_json(const RankAccount& a) {
  return {{"rank", a.rank}, {"host", a.host}, {"threads", a.threads}, {"samples", a.samples},
          {"wall_time_s", a.wall_time_s}};
}

RankAccount account_of(const nlohmann::json& j) {
  return {j.at("rank").get<int>(), j.at("host").get<std::string>(), j.at("threads").get<int>(),
          j.at("samples").get<std::size_t>(), j.at("wall_time_s").get<double>()};
}

/// The state of rank 0 while rows arrive.
struct Gathering {
  const Campaign& campaign;
  SamplesWriter& writer;
  ProgressDisplay& progress;
  CampaignRun& run;

  void add_row(std::string_view line) {
    const std::string_view text = line.substr(0, line.size() - 1);  // without the newline
    std::optional<SampleRecord> r =
        parse_csv_line(text, campaign.dispersions.size(), campaign.outputs.size());
    if (!r) throw std::runtime_error("a rank sent a row that does not parse: " + std::string(line));
    writer.write(std::string(line));
    run.rows.emplace(r->index, std::move(*r));
    ++run.flown;
    progress.advance();
  }
  /// Rows one after the other, each with its newline.
  void add_rows(std::string_view rows) {
    for (std::size_t end = rows.find('\n'); end != std::string_view::npos; end = rows.find('\n')) {
      add_row(rows.substr(0, end + 1));
      rows.remove_prefix(end + 1);
    }
  }
};

/// Runs the threads of this rank over `share`, handing each finished row to `deliver` on the
/// calling thread and calling `poll` between rows (rank 0 takes the other ranks' messages).
template <typename Deliver, typename Poll>
void fly_on_threads(const Campaign& c, const std::vector<std::uint64_t>& share, int threads,
                    Deliver&& deliver, Poll&& poll) {
  RowQueue queue;
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&c, &share, &next, &queue] { fly_share(c, share, next, queue); });
  }
  std::deque<std::string> rows;
  try {
    while (queue.take(rows, threads)) {
      for (const std::string& row : rows) deliver(row);
      rows.clear();
      poll();
    }
  } catch (...) {
    next = share.size();  // the threads stop after their current sample
    for (std::thread& t : pool) t.join();
    throw;
  }
  for (std::thread& t : pool) t.join();
  if (std::exception_ptr e = queue.error()) std::rethrow_exception(e);
}

/// This rank's part of `missing`: every size-th sample from its rank on.
std::vector<std::uint64_t> share_of(const std::vector<std::uint64_t>& missing, const Cluster& cl) {
  std::vector<std::uint64_t> share;
  for (std::size_t k = static_cast<std::size_t>(cl.rank()); k < missing.size();
       k += static_cast<std::size_t>(cl.size())) {
    share.push_back(missing[k]);
  }
  return share;
}

/// Rank 0's reading of samples.csv and the samples to fly; an empty list with the flag value
/// k_abort tells the other ranks that rank 0 failed before flying.
constexpr std::uint64_t k_abort = ~std::uint64_t{0};

std::vector<std::uint64_t> plan_on_root(const Campaign& c, const RunnerOptions& o,
                                        CampaignRun& run) {
  io::prepare_output_dir(o.out_dir, "-o");
  if (o.resume) run.rows = read_samples_for_resume(o.out_dir / "samples.csv", c);
  run.resumed = run.rows.size();
  return missing_samples(c, run.rows);
}

}  // namespace

int thread_count(int requested, const Cluster& cluster) {
  if (requested > 0) return requested;
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, hardware / cluster.ranks_on_host());
}

CampaignRun run_campaign(const Campaign& c, const RunnerOptions& o, const Cluster& cluster) {
  CampaignRun run;
  std::vector<std::uint64_t> missing;
  if (cluster.root()) {
    try {
      missing = plan_on_root(c, o, run);
    } catch (...) {
      std::vector<std::uint64_t> abort{k_abort};
      cluster.broadcast(abort);
      throw;
    }
  }
  cluster.broadcast(missing);
  if (missing.size() == 1 && missing.front() == k_abort) {
    throw std::runtime_error("rank 0 stopped before flying");
  }
  const std::vector<std::uint64_t> share = share_of(missing, cluster);
  const int threads = static_cast<int>(std::min<std::size_t>(
      static_cast<std::size_t>(thread_count(o.threads, cluster)), std::max<std::size_t>(share.size(), 1)));
  const auto start = Clock::now();
  RankAccount mine{cluster.rank(), Cluster::host(), threads, share.size(), 0.0};
  if (!cluster.root()) {
    std::string batch;
    auto sent = Clock::now();
    const auto send = [&](bool now) {
      if (batch.empty() || (!now && Clock::now() - sent < k_batch)) return;
      cluster.send_to_root(MessageTag::rows, batch);
      batch.clear();
      sent = Clock::now();
    };
    fly_on_threads(c, share, threads, [&](const std::string& row) { batch += row; },
                   [&] { send(false); });
    send(true);
    mine.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
    cluster.send_to_root(MessageTag::done, account_json(mine).dump());
    run.ranks.push_back(mine);
    return run;
  }
  SamplesWriter writer(o.out_dir / "samples.csv", c, o.resume);
  ProgressDisplay progress(missing.size(), o.quiet);
  Gathering gather{c, writer, progress, run};
  std::vector<RankAccount> others;
  const auto poll = [&] {
    MessageTag tag{};
    std::string text;
    while (cluster.receive(tag, text)) {
      if (tag == MessageTag::rows) gather.add_rows(text);
      if (tag == MessageTag::done) others.push_back(account_of(nlohmann::json::parse(text)));
    }
  };
  fly_on_threads(c, share, threads, [&](const std::string& row) { gather.add_row(row); }, poll);
  while (static_cast<int>(others.size()) + 1 < cluster.size()) {
    poll();
    std::this_thread::sleep_for(k_poll);
  }
  writer.sync();
  mine.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  run.wall_time_s = mine.wall_time_s;
  run.ranks.push_back(mine);
  std::sort(others.begin(), others.end(), [](const RankAccount& a, const RankAccount& b) { return a.rank < b.rank; });
  run.ranks.insert(run.ranks.end(), others.begin(), others.end());
  return run;
}

}  // namespace simspace::campaign
