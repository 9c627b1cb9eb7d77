#pragma once
// The force step as a oneTBB flow graph over blocks. Even blocks' pair tasks start at once; an odd
// block's pair task waits for both even neighbours (they write into its particles and it writes into
// theirs); block b is finished (walls, gravity, integration) once pairs(b) and pairs(b-1) are done.
// No global barrier between pairs and integration, no atomics, no locks.
#include "engine/block_layout.hpp"

#include <oneapi/tbb/flow_graph.h>
#include <oneapi/tbb/task_arena.h>

#include <functional>
#include <memory>
#include <vector>

namespace sfrdem {

class StepGraph {
 public:
  explicit StepGraph(int threads);
  // Runs one step; rebuilds the graph when the block layout changed shape.
  void run(const BlockLayout& layout, const std::function<void(int)>& pairs, const std::function<void(int)>& finish);
  void for_each(std::size_t n, const std::function<void(std::size_t)>& task);

 private:
  void build(const BlockLayout& layout);

  tbb::task_arena arena_;
  std::unique_ptr<tbb::flow::graph> graph_;
  std::unique_ptr<tbb::flow::broadcast_node<tbb::flow::continue_msg>> start_;
  std::vector<std::unique_ptr<tbb::flow::continue_node<tbb::flow::continue_msg>>> pair_nodes_;
  std::vector<std::unique_ptr<tbb::flow::continue_node<tbb::flow::continue_msg>>> finish_nodes_;
  int count_ = 0;
  bool cyclic_ = false;
  const std::function<void(int)>* pairs_ = nullptr;
  const std::function<void(int)>* finish_ = nullptr;
};

}  // namespace sfrdem
