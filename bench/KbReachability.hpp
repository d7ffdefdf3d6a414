#pragma once

// The program of the knowledge-base benchmarks kb_externals and kb_wrapper (thesis §12.1 used up
// to 1800 externals): a transitive closure `reachable/2` over N edges, each guarded by an
// external. The edges form chains of 10, so the closure has 5.5 N atoms when every edge is on.
#include <clingo.hh>

#include <random>
#include <string>
#include <vector>

namespace knowteam::bench {

constexpr int kChain = 10;

inline std::vector<std::pair<int, int>> chainEdges(int n) {
  std::vector<std::pair<int, int>> edges;
  for (int i = 0; i < n; ++i) {
    const int chain = i / kChain;
    const int node = chain * (kChain + 1) + i % kChain;
    edges.emplace_back(node, node + 1);
  }
  return edges;
}

inline std::string edgeFacts(const std::vector<std::pair<int, int>>& edges) {
  std::string out;
  for (const auto& [a, b] : edges) {
    out += "edge(" + std::to_string(a) + "," + std::to_string(b) + ").";
  }
  return out;
}

constexpr const char* kReachability =
    "#external on(X,Y) : edge(X,Y).\n"
    "reachable(X,Y) :- edge(X,Y), on(X,Y).\n"
    "reachable(X,Z) :- reachable(X,Y), edge(Y,Z), on(Y,Z).\n";

// The same closure without externals, for solving from scratch: `on/2` are facts.
constexpr const char* kReachabilityFacts =
    "reachable(X,Y) :- edge(X,Y), on(X,Y).\n"
    "reachable(X,Z) :- reachable(X,Y), edge(Y,Z), on(Y,Z).\n";

inline Clingo::Symbol onAtom(const std::pair<int, int>& edge) {
  return Clingo::Function("on", {Clingo::Number(edge.first), Clingo::Number(edge.second)});
}

// Which edges are on; each cycle flips 1 % of them, chosen by a seeded generator.
class EdgeWorld {
 public:
  explicit EdgeWorld(int n, unsigned seed = 42) : edges_(chainEdges(n)), on_(n, true), rng_(seed) {}

  const std::vector<std::pair<int, int>>& edges() const { return edges_; }
  bool on(std::size_t i) const { return on_[i]; }

  // The indices flipped this cycle (at least one).
  std::vector<std::size_t> flip() {
    const std::size_t count = std::max<std::size_t>(1, edges_.size() / 100);
    std::uniform_int_distribution<std::size_t> pick(0, edges_.size() - 1);
    std::vector<std::size_t> flipped;
    for (std::size_t k = 0; k < count; ++k) {
      const auto i = pick(rng_);
      on_[i] = !on_[i];
      flipped.push_back(i);
    }
    return flipped;
  }

  std::string onFacts() const {
    std::string out;
    for (std::size_t i = 0; i < edges_.size(); ++i) {
      if (on_[i]) {
        out +=
            "on(" + std::to_string(edges_[i].first) + "," + std::to_string(edges_[i].second) + ").";
      }
    }
    return out;
  }

 private:
  std::vector<std::pair<int, int>> edges_;
  std::vector<bool> on_;
  std::mt19937 rng_;
};

}  // namespace knowteam::bench
