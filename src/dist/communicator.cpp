#include "dist/communicator.hpp"

#include "core/error.hpp"

#include <cstdlib>
#include <limits>

#ifdef SHM_WITH_MPI
#include <mpi.h>
#endif

namespace shm::dist {
namespace {

#ifdef SHM_WITH_MPI
// MPI counts are int; the project's buffers stay far below, but a silent wrap would corrupt data.
int count(std::size_t n) {
  if (n > std::size_t(std::numeric_limits<int>::max()))
    throw core::Error("dist", "message of " + std::to_string(n) + " elements exceeds MPI's int count");
  return int(n);
}
#endif

}  // namespace

bool Communicator::launched() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"})
    if (std::getenv(var)) return true;
  return false;
}

Communicator::Communicator([[maybe_unused]] int& argc, [[maybe_unused]] char**& argv) {
#ifdef SHM_WITH_MPI
  // Without a launcher stay a plain process: OpenMPI's singleton start would spawn helper daemons
  // for nothing (and is slow or fails in containers).
  if (!launched()) return;
  int already = 0;
  MPI_Initialized(&already);
  if (!already) {
    MPI_Init(&argc, &argv);
    initialised_ = true;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#endif
}

Communicator::~Communicator() {
#ifdef SHM_WITH_MPI
  if (initialised_) MPI_Finalize();
#endif
}

void Communicator::allreduceSum([[maybe_unused]] std::span<float> values) const {
#ifdef SHM_WITH_MPI
  if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, values.data(), count(values.size()), MPI_FLOAT, MPI_SUM, MPI_COMM_WORLD);
#endif
}

void Communicator::allreduceSum([[maybe_unused]] std::span<double> values) const {
#ifdef SHM_WITH_MPI
  if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, values.data(), count(values.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
#endif
}

void Communicator::broadcast([[maybe_unused]] std::span<float> values, int root) const {
  if (root < 0 || root >= size_) throw core::Error("dist", "broadcast from rank " + std::to_string(root) + " of " + std::to_string(size_));
#ifdef SHM_WITH_MPI
  if (size_ > 1) MPI_Bcast(values.data(), count(values.size()), MPI_FLOAT, root, MPI_COMM_WORLD);
#endif
}

void Communicator::broadcast([[maybe_unused]] std::string& bytes, int root) const {
  if (root < 0 || root >= size_) throw core::Error("dist", "broadcast from rank " + std::to_string(root) + " of " + std::to_string(size_));
#ifdef SHM_WITH_MPI
  if (size_ == 1) return;
  unsigned long long n = bytes.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, root, MPI_COMM_WORLD);
  bytes.resize(std::size_t(n));
  MPI_Bcast(bytes.data(), count(bytes.size()), MPI_CHAR, root, MPI_COMM_WORLD);
#endif
}

std::vector<std::string> Communicator::gather(const std::string& bytes) const {
  if (size_ == 1) return {bytes};
  std::vector<std::string> out;
#ifdef SHM_WITH_MPI
  const int mine = count(bytes.size());
  std::vector<int> lengths(rank_ == 0 ? std::size_t(size_) : 0), offsets(lengths.size());
  MPI_Gather(&mine, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::string all;
  if (rank_ == 0) {
    std::size_t total = 0;
    for (std::size_t r = 0; r < lengths.size(); ++r) {
      offsets[r] = count(total);
      total += std::size_t(lengths[r]);
    }
    all.resize(std::size_t(count(total)));
  }
  MPI_Gatherv(bytes.data(), mine, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  for (std::size_t r = 0; r < lengths.size(); ++r) out.push_back(all.substr(std::size_t(offsets[r]), std::size_t(lengths[r])));
#endif
  return out;
}

void Communicator::barrier() const {
#ifdef SHM_WITH_MPI
  if (size_ > 1) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

void Communicator::abort(int code) const {
#ifdef SHM_WITH_MPI
  if (size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

}  // namespace shm::dist
