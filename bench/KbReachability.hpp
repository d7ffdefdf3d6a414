#pragma once

// The program of the knowledge-base benchmarks kb_externals and kb_wrapper (thesis §12.1 used up
// to 1800 externals): a transitive closure `reachable/2` over N edges, each guarded by an
// external. The edges form chains of 10, so the closure has 5.5 N atoms when every edge is on.
#include <clingo.hh>

#include <algorithm>
#include <chrono>
#include <random>
#include <string>
#include <time.h>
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

using Changes = std::vector<std::pair<Clingo::Symbol, Clingo::TruthValue>>;

// The externals to assign for the edges flipped this cycle.
inline Changes flipChanges(EdgeWorld& world) {
  Changes out;
  for (auto i : world.flip()) {
    out.emplace_back(onAtom(world.edges()[i]),
                     world.on(i) ? Clingo::TruthValue::True : Clingo::TruthValue::False);
  }
  return out;
}

// The same cycle with raw clingo calls, as a user who knows clingo's API would write it: the
// externals' solver literals looked up once (clingo's look-up by symbol costs far more than the
// assignment), assign_external, solve, copy the model's shown symbols.
class RawCycle {
 public:
  // `options`: clingo command-line options for its Control (e.g. "--configuration=frumpy").
  explicit RawCycle(int n, const std::vector<const char*>& options = {})
      : world_(n), control_(Clingo::StringSpan{options.data(), options.size()}) {
    const auto program = edgeFacts(world_.edges()) + kReachability;
    control_.add("base", {}, program.c_str());
    control_.ground({{"base", {}}});
    auto atoms = control_.symbolic_atoms();
    for (const auto& e : world_.edges()) {
      literals_.push_back(atoms.find(onAtom(e))->literal());
      control_.assign_external(literals_.back(), Clingo::TruthValue::True);
    }
  }

  // One cycle; returns the model's size. Without `readModel` the model is found but not read:
  // the cost of clingo's solving step alone, a floor for any cycle through clingo.
  std::size_t cycle(bool readModel = true) {
    for (auto i : world_.flip()) {
      control_.assign_external(literals_[i],
                               world_.on(i) ? Clingo::TruthValue::True : Clingo::TruthValue::False);
    }
    auto handle = control_.solve();
    for (const auto& m : handle) {
      if (readModel) {
        symbols_ = m.symbols(Clingo::ShowType::Shown);
      }
      break;
    }
    handle.get();
    return symbols_.size();
  }

 private:
  EdgeWorld world_;
  Clingo::Control control_;
  std::vector<Clingo::literal_t> literals_;
  std::vector<Clingo::Symbol> symbols_;
};

// Wall-clock and process CPU time of one cycle. On a shared machine the wall clock includes
// time the scheduler gave to other processes (whole 4 ms time slices); the CPU time of the
// process (all its threads, so a worker thread's hand-offs and spins count) does not.
struct Sample {
  double wallNs = 0;
  double cpuNs = 0;
};

inline double processCpuNs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e9 + static_cast<double>(t.tv_nsec);
}

template <typename Body>
Sample timed(Body&& body) {
  const double cpu0 = processCpuNs();
  const auto wall0 = std::chrono::steady_clock::now();
  body();
  const auto wall1 = std::chrono::steady_clock::now();
  const double cpu1 = processCpuNs();
  return {std::chrono::duration<double, std::nano>(wall1 - wall0).count(), cpu1 - cpu0};
}

struct Medians {
  double wallNs = 0;
  double cpuNs = 0;
};

inline Medians medians(const std::vector<Sample>& samples) {
  std::vector<double> wall;
  std::vector<double> cpu;
  for (const auto& s : samples) {
    wall.push_back(s.wallNs);
    cpu.push_back(s.cpuNs);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
}

}  // namespace knowteam::bench
