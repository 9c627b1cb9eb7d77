#include "engine/step_graph.hpp"

#include <oneapi/tbb/parallel_for.h>

namespace sfrdem {

using tbb::flow::continue_msg;
using tbb::flow::continue_node;

StepGraph::StepGraph(int threads) : arena_(threads) {}

void StepGraph::build(const BlockLayout& layout) {
  pair_nodes_.clear();
  finish_nodes_.clear();
  start_.reset();
  graph_ = std::make_unique<tbb::flow::graph>();
  start_ = std::make_unique<tbb::flow::broadcast_node<continue_msg>>(*graph_);
  count_ = layout.count;
  cyclic_ = layout.cyclic;
  for (int b = 0; b < count_; ++b) {
    pair_nodes_.push_back(std::make_unique<continue_node<continue_msg>>(
        *graph_, [this, b](const continue_msg&) { (*pairs_)(b); }));
    finish_nodes_.push_back(std::make_unique<continue_node<continue_msg>>(
        *graph_, [this, b](const continue_msg&) { (*finish_)(b); }));
  }
  for (int b = 0; b < count_; ++b) {
    auto& pairs = *pair_nodes_[b];
    if (b % 2 == 0) {
      tbb::flow::make_edge(*start_, pairs);
    } else {
      // Both even neighbours (the previous one always exists for odd b).
      tbb::flow::make_edge(*pair_nodes_[layout.previous(b)], pairs);
      if (const int n = layout.next(b); n >= 0) tbb::flow::make_edge(*pair_nodes_[n], pairs);
    }
    tbb::flow::make_edge(pairs, *finish_nodes_[b]);
    if (const int p = layout.previous(b); p >= 0) tbb::flow::make_edge(*pair_nodes_[p], *finish_nodes_[b]);
  }
}

void StepGraph::run(const BlockLayout& layout, const std::function<void(int)>& pairs,
                    const std::function<void(int)>& finish) {
  pairs_ = &pairs;
  finish_ = &finish;
  arena_.execute([&] {
    if (!graph_ || count_ != layout.count || cyclic_ != layout.cyclic) build(layout);
    start_->try_put(continue_msg());
    graph_->wait_for_all();
  });
}

void StepGraph::for_each(std::size_t n, const std::function<void(std::size_t)>& task) {
  arena_.execute([&] {
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t k) { task(k); });
  });
}

}  // namespace sfrdem
