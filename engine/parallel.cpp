#include "engine/parallel.hpp"

#include "engine/step_graph.hpp"

#include <omp.h>

#include <stdexcept>
#include <vector>

namespace sfrdem {

ThreadRuntime parse_thread_runtime(const std::string& name) {
  if (name == "tbb") return ThreadRuntime::tbb;
  if (name == "openmp") return ThreadRuntime::openmp;
  throw std::invalid_argument("unknown thread runtime '" + name + "' (tbb or openmp)");
}

const char* thread_runtime_name(ThreadRuntime runtime) { return runtime == ThreadRuntime::tbb ? "tbb" : "openmp"; }

Parallel::Parallel(int threads, ThreadRuntime runtime) : threads_(threads), runtime_(runtime) {
  if (threads < 1) throw std::invalid_argument("thread count must be at least 1");
  if (runtime_ == ThreadRuntime::tbb) graph_ = std::make_unique<StepGraph>(threads);
}

Parallel::~Parallel() = default;

void Parallel::for_each(std::size_t n, const std::function<void(std::size_t)>& task) {
  if (threads_ == 1 || n <= 1) {
    for (std::size_t k = 0; k < n; ++k) task(k);
    return;
  }
  if (runtime_ == ThreadRuntime::tbb) {
    graph_->for_each(n, task);
    return;
  }
  const long count = static_cast<long>(n);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads_)
  for (long k = 0; k < count; ++k) task(static_cast<std::size_t>(k));
}

void Parallel::run_blocks_in_order(const BlockLayout& layout, const std::function<void(int)>& pairs,
                                   const std::function<void(int)>& finish) {
  // One thread, in an order that works along the blocks, so that a block's data is still in cache
  // when its odd neighbour and its finishing task come: each even block's pairs, then the odd block
  // below (both its even neighbours are done), then every finishing task that has become ready. Each
  // block receives its pair forces in the same order as in the task graph (its even pair task first),
  // so the bits do not depend on the thread count.
  const int count = layout.count;
  std::vector<char> paired(count, 0), finished(count, 0);
  auto try_finish = [&](int b) {
    const int p = layout.previous(b);
    if (b < 0 || finished[b] || !paired[b] || (p >= 0 && !paired[p])) return;
    finish(b);
    finished[b] = 1;
  };
  auto run_pairs = [&](int b) {
    pairs(b);
    paired[b] = 1;
    try_finish(b);
    try_finish(layout.next(b));
  };
  for (int b = 0; b < count; b += 2) {
    run_pairs(b);
    if (b >= 1) run_pairs(b - 1);
  }
  for (int b = 1; b < count; b += 2)
    if (!paired[b]) run_pairs(b);
  for (int b = 0; b < count; ++b) try_finish(b);
}

void Parallel::run_blocks(const BlockLayout& layout, const std::function<void(int)>& pairs,
                          const std::function<void(int)>& finish) {
  const int count = layout.count;
  if (threads_ == 1 || count == 1) {
    run_blocks_in_order(layout, pairs, finish);
    return;
  }
  if (runtime_ == ThreadRuntime::tbb) {
    graph_->run(layout, pairs, finish);
    return;
  }
  const int even = (count + 1) / 2, odd = count / 2;
#pragma omp parallel num_threads(threads_)
  {
#pragma omp for schedule(dynamic, 1)
    for (int k = 0; k < even; ++k) pairs(2 * k);
#pragma omp for schedule(dynamic, 1)
    for (int k = 0; k < odd; ++k) pairs(2 * k + 1);
#pragma omp for schedule(dynamic, 1)
    for (int b = 0; b < count; ++b) finish(b);
  }
}

}  // namespace sfrdem
