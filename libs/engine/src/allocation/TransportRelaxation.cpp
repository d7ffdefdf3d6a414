#include "TransportRelaxation.hpp"

#include <cmath>
#include <deque>
#include <limits>

namespace knowteam::engine {

namespace {

struct Edge {
  int to;
  int capacity;
  double cost;
};

class Flow {
 public:
  explicit Flow(int nodes) : adjacent_(static_cast<std::size_t>(nodes)) {}
  int add(int from, int to, int capacity, double cost) {
    adjacent_[static_cast<std::size_t>(from)].push_back(static_cast<int>(edges_.size()));
    edges_.push_back({to, capacity, cost});
    adjacent_[static_cast<std::size_t>(to)].push_back(static_cast<int>(edges_.size()));
    edges_.push_back({from, 0, -cost});
    return static_cast<int>(edges_.size()) - 2;
  }
  // Pushes `amount` units from s to t along shortest paths (SPFA, negative costs allowed);
  // returns how many went through.
  int push(int s, int t, int amount) {
    const auto n = adjacent_.size();
    int sent = 0;
    while (sent < amount) {
      std::vector<double> distance(n, std::numeric_limits<double>::infinity());
      std::vector<int> via(n, -1);
      std::vector<bool> queued(n, false);
      std::deque<int> queue{s};
      distance[static_cast<std::size_t>(s)] = 0.0;
      while (!queue.empty()) {
        const int u = queue.front();
        queue.pop_front();
        queued[static_cast<std::size_t>(u)] = false;
        for (const int e : adjacent_[static_cast<std::size_t>(u)]) {
          const Edge& edge = edges_[static_cast<std::size_t>(e)];
          const double d = distance[static_cast<std::size_t>(u)] + edge.cost;
          if (edge.capacity > 0 && d < distance[static_cast<std::size_t>(edge.to)] - 1e-12) {
            distance[static_cast<std::size_t>(edge.to)] = d;
            via[static_cast<std::size_t>(edge.to)] = e;
            if (!queued[static_cast<std::size_t>(edge.to)]) {
              queued[static_cast<std::size_t>(edge.to)] = true;
              queue.push_back(edge.to);
            }
          }
        }
      }
      if (via[static_cast<std::size_t>(t)] < 0) {
        break;
      }
      int bottleneck = amount - sent;
      for (int v = t; v != s;) {
        const Edge& edge = edges_[static_cast<std::size_t>(via[static_cast<std::size_t>(v)])];
        bottleneck = std::min(bottleneck, edge.capacity);
        v = edges_[static_cast<std::size_t>(via[static_cast<std::size_t>(v)] ^ 1)].to;
      }
      for (int v = t; v != s;) {
        const int e = via[static_cast<std::size_t>(v)];
        edges_[static_cast<std::size_t>(e)].capacity -= bottleneck;
        edges_[static_cast<std::size_t>(e ^ 1)].capacity += bottleneck;
        v = edges_[static_cast<std::size_t>(e ^ 1)].to;
      }
      sent += bottleneck;
    }
    return sent;
  }
  int flowOn(int edge) const { return edges_[static_cast<std::size_t>(edge ^ 1)].capacity; }

 private:
  std::vector<Edge> edges_;
  std::vector<std::vector<int>> adjacent_;
};

}  // namespace

TransportSolution solveTransport(const TransportProblem& p) {
  const int classes = static_cast<int>(p.classSize.size());
  const int eps = static_cast<int>(p.minimum.size());
  // Nodes: source, classes, entry points, sink.
  const int source = 0;
  const int sink = 1 + classes + eps;
  Flow flow(sink + 1);
  int total = 0;
  // A bonus large enough that meeting a minimum always beats any utility.
  double bonus = 1.0;
  for (const auto& row : p.value) {
    for (const double v : row) {
      if (!std::isnan(v)) {
        bonus += std::abs(v);
      }
    }
  }
  std::vector<std::vector<int>> assign(static_cast<std::size_t>(classes),
                                       std::vector<int>(static_cast<std::size_t>(eps), -1));
  for (int k = 0; k < classes; ++k) {
    flow.add(source, 1 + k, p.classSize[static_cast<std::size_t>(k)], 0.0);
    total += p.classSize[static_cast<std::size_t>(k)];
    flow.add(1 + k, sink, p.classSize[static_cast<std::size_t>(k)], 0.0);  // idle
    for (int e = 0; e < eps; ++e) {
      const double v = p.value[static_cast<std::size_t>(k)][static_cast<std::size_t>(e)];
      if (!std::isnan(v)) {
        assign[static_cast<std::size_t>(k)][static_cast<std::size_t>(e)] =
            flow.add(1 + k, 1 + classes + e, p.classSize[static_cast<std::size_t>(k)], -v);
      }
    }
  }
  std::vector<int> mandatory(static_cast<std::size_t>(eps), -1);
  for (int e = 0; e < eps; ++e) {
    const int lo = std::max(0, p.minimum[static_cast<std::size_t>(e)]);
    const int hi = std::max(lo, p.maximum[static_cast<std::size_t>(e)]);
    if (lo > 0) {
      mandatory[static_cast<std::size_t>(e)] = flow.add(1 + classes + e, sink, lo, -bonus);
    }
    if (hi > lo) {
      flow.add(1 + classes + e, sink, hi - lo, 0.0);
    }
  }
  flow.push(source, sink, total);
  TransportSolution s;
  s.feasible = true;
  for (int e = 0; e < eps; ++e) {
    const int m = mandatory[static_cast<std::size_t>(e)];
    if (m >= 0 && flow.flowOn(m) < p.minimum[static_cast<std::size_t>(e)]) {
      s.feasible = false;
    }
  }
  s.count.assign(static_cast<std::size_t>(classes),
                 std::vector<int>(static_cast<std::size_t>(eps), 0));
  for (int k = 0; k < classes; ++k) {
    for (int e = 0; e < eps; ++e) {
      const int edge = assign[static_cast<std::size_t>(k)][static_cast<std::size_t>(e)];
      if (edge >= 0) {
        const int n = flow.flowOn(edge);
        s.count[static_cast<std::size_t>(k)][static_cast<std::size_t>(e)] = n;
        s.value += n * p.value[static_cast<std::size_t>(k)][static_cast<std::size_t>(e)];
      }
    }
  }
  return s;
}

}  // namespace knowteam::engine
