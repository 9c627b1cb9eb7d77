#pragma once
// The thread runtime of a simulation: oneTBB (default; the step runs as a task graph over blocks) or
// OpenMP (the same blocks in two colour phases), chosen at run time. Only one runtime is ever active
// for a simulation. Results do not depend on the runtime or the number of threads (block_layout.hpp).
#include "engine/block_layout.hpp"

#include <functional>
#include <memory>
#include <string>

namespace sfrdem {

enum class ThreadRuntime { tbb, openmp };

ThreadRuntime parse_thread_runtime(const std::string& name);
const char* thread_runtime_name(ThreadRuntime runtime);

class StepGraph;

class Parallel {
 public:
  Parallel(int threads, ThreadRuntime runtime);
  ~Parallel();
  Parallel(const Parallel&) = delete;
  Parallel& operator=(const Parallel&) = delete;

  int threads() const { return threads_; }
  ThreadRuntime runtime() const { return runtime_; }

  // Calls task(k) for every k in [0, n), concurrently.
  void for_each(std::size_t n, const std::function<void(std::size_t)>& task);

  // One force step over the blocks of `layout`: pairs(b) for every block, each running only while
  // neither neighbour block's pairs run (they write into the same particles); then finish(b) as soon
  // as every pair task that writes into block b is done.
  void run_blocks(const BlockLayout& layout, const std::function<void(int)>& pairs,
                  const std::function<void(int)>& finish);

 private:
  void run_blocks_in_order(const BlockLayout& layout, const std::function<void(int)>& pairs,
                           const std::function<void(int)>& finish);

  int threads_;
  ThreadRuntime runtime_;
  std::unique_ptr<StepGraph> graph_;  // oneTBB only
};

}  // namespace sfrdem
