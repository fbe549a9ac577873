#pragma once
// The processes of one run, as MPI sees them. This module is the only user of MPI headers: the rest
// of the project talks to other ranks through this wrapper (and rl::Collective on top of it). Built
// without MPI, or started without mpirun / mpiexec, it is a group of one process in which every
// operation leaves its data as it is, so the tools run unchanged on a single machine.

#include <span>
#include <string>
#include <vector>

namespace shm::dist {

class Communicator {
public:
  /// Joins MPI_COMM_WORLD when the process was launched by an MPI launcher and the build has MPI
  /// (initialising MPI, which may consume launcher arguments); otherwise a single-process group.
  Communicator(int& argc, char**& argv);
  /// Finalises MPI if this object initialised it.
  ~Communicator();
  Communicator(const Communicator&) = delete;
  Communicator& operator=(const Communicator&) = delete;

  /// Whether the environment says an MPI launcher started this process (OpenMPI, MPICH or PMIx).
  static bool launched();

  /// This process's index, 0 .. size() - 1.
  int rank() const { return rank_; }
  /// Number of processes in the run.
  int size() const { return size_; }

  /// Element-wise sum over all ranks, in place, on every rank.
  void allreduceSum(std::span<float> values) const;
  /// Element-wise sum over all ranks, in place, on every rank.
  void allreduceSum(std::span<double> values) const;
  /// Overwrites `values` with those of rank `root` (every rank passes the same length).
  void broadcast(std::span<float> values, int root = 0) const;
  /// Overwrites `bytes` with those of rank `root` (lengths may differ before the call).
  void broadcast(std::string& bytes, int root = 0) const;
  /// Every rank's `bytes` in rank order on rank 0; an empty vector on the others.
  std::vector<std::string> gather(const std::string& bytes) const;
  /// Returns once every rank has called it.
  void barrier() const;
  /// Ends every rank of the run with exit code `code` (a failure on one rank must not leave the
  /// others waiting in a collective call forever); a single process just exits.
  [[noreturn]] void abort(int code) const;

private:
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;  // this object called MPI_Init and must finalise
};

}  // namespace shm::dist
