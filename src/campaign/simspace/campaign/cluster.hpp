#pragma once
/// The processes of a campaign: one (no MPI, or a program not started by mpirun) or the ranks
/// of MPI_COMM_WORLD. Rank 0 reads and writes the files; the others fly their share of the
/// samples and send their finished rows to it as text, a batch at a time. Only the thread that made the Cluster
/// calls it (MPI_THREAD_FUNNELED): the flying threads hand their rows to it.

#include <cstdint>
#include <string>
#include <vector>

namespace simspace::campaign {

/// What a message between ranks carries.
enum class MessageTag : int {
  rows = 1,  ///< samples.csv rows, each with its newline
  done = 2,  ///< a rank's account (JSON) after its last row
};

class Cluster {
 public:
  /// Joins MPI_COMM_WORLD when the process was started by an MPI launcher (its environment
  /// names a rank: OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK) and the program was built with
  /// MPI; otherwise a cluster of one.
  Cluster();
  ~Cluster();
  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;

  int rank() const noexcept { return rank_; }
  int size() const noexcept { return size_; }
  bool root() const noexcept { return rank_ == 0; }
  /// Whether this build can use MPI at all.
  static bool built_with_mpi() noexcept;
  /// The host name of this process.
  static std::string host();
  /// The ranks that share this host (OMPI_COMM_WORLD_LOCAL_SIZE; 1 when not known).
  int ranks_on_host() const noexcept { return local_size_; }

  /// Rank 0's `values` on every rank (each other rank's are replaced).
  void broadcast(std::vector<std::uint64_t>& values) const;
  /// Sends `text` to rank 0 (from another rank).
  void send_to_root(MessageTag tag, const std::string& text) const;
  /// On rank 0: takes one message that has arrived, if any (does not wait).
  bool receive(MessageTag& tag, std::string& text) const;

 private:
  int rank_ = 0;
  int size_ = 1;
  int local_size_ = 1;
  bool mpi_ = false;
};

}  // namespace simspace::campaign
