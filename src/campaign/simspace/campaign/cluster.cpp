#include "simspace/campaign/cluster.hpp"

#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

#ifdef SIMSPACE_HAVE_MPI
#include <mpi.h>
#endif

namespace simspace::campaign {
namespace {

bool started_by_mpi_launcher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

int local_ranks() {
  const char* text = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  const int n = text != nullptr ? std::atoi(text) : 1;
  return n > 0 ? n : 1;
}

}  // namespace

bool Cluster::built_with_mpi() noexcept {
#ifdef SIMSPACE_HAVE_MPI
  return true;
#else
  return false;
#endif
}

std::string Cluster::host() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

#ifdef SIMSPACE_HAVE_MPI

Cluster::Cluster() {
  if (!started_by_mpi_launcher()) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("the MPI library does not allow threads (MPI_THREAD_FUNNELED)");
  }
  mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  local_size_ = local_ranks();
}

Cluster::~Cluster() {
  if (mpi_) MPI_Finalize();
}

void Cluster::broadcast(std::vector<std::uint64_t>& values) const {
  if (!mpi_) return;
  unsigned long long n = values.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  values.resize(static_cast<std::size_t>(n));
  static_assert(sizeof(unsigned long long) == sizeof(std::uint64_t));
  if (n > 0) MPI_Bcast(values.data(), static_cast<int>(n), MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
}

void Cluster::send_to_root(MessageTag tag, const std::string& text) const {
  if (!mpi_) throw std::logic_error("send_to_root without MPI");
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, static_cast<int>(tag),
           MPI_COMM_WORLD);
}

bool Cluster::receive(MessageTag& tag, std::string& text) const {
  if (!mpi_) return false;
  int arrived = 0;
  MPI_Status status;
  MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status);
  if (arrived == 0) return false;
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  text.resize(static_cast<std::size_t>(count));
  MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  tag = static_cast<MessageTag>(status.MPI_TAG);
  return true;
}

#else

Cluster::Cluster() {
  const char* world = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (world != nullptr && std::atoi(world) > 1) {
    throw std::runtime_error("started by mpirun with several ranks, but this simspace was built "
                             "without MPI (configure with SIMSPACE_MPI=ON and an MPI installed)");
  }
  if (started_by_mpi_launcher()) local_size_ = local_ranks();
}
Cluster::~Cluster() = default;
void Cluster::broadcast(std::vector<std::uint64_t>&) const {}
void Cluster::send_to_root(MessageTag, const std::string&) const {
  throw std::logic_error("send_to_root without MPI");
}
bool Cluster::receive(MessageTag&, std::string&) const { return false; }

#endif

}  // namespace simspace::campaign
