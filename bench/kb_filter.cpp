// Benchmark 3 of issue 3: filter-query latency on a model of 10^6 atoms with a template that
// matches 10 of them. Peer: a linear scan of the model with the same matcher (no index).
//   build/bin/bench/kb_filter [OUTDIR]
// Goal: at most 100 µs.
#include <cstdio>

#include "BenchTable.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

using namespace knowteam;

namespace {

volatile std::size_t sink = 0;

constexpr int kAtoms = 1'000'000;
constexpr int kMatches = 10;

// 999,990 at(object, room) atoms over 1000 rooms, and 10 target(object, colour) atoms.
const char* kProgram =
    "at(O, r(O \\ 1000)) :- O = 1..999990.\n"
    "target(O, red) :- O = 1..10.\n";

double scan(const std::vector<Clingo::Symbol>& model, const kb::FilterQuery& query) {
  return bench::measure(
      [&] {
        std::vector<Clingo::Symbol> out;
        for (auto s : model) {
          if (query.matches(s)) {
            out.push_back(s);
          }
        }
        sink = sink + out.size();
      },
      1, 5);
}

}  // namespace

int main(int argc, char** argv) {
  kb::KnowledgeBase kb;
  kb.add("base", {}, kProgram);
  kb.ground("base");
  const auto result = kb.solve(1);
  const auto& model = result.models.at(0).symbols;
  std::printf("model: %zu atoms\n", model.size());
  if (model.size() != static_cast<std::size_t>(kAtoms)) {
    std::fprintf(stderr, "expected %d atoms\n", kAtoms);
    return 1;
  }
  bench::Table table("kb_filter");

  const auto selective = kb::FilterQuery::parse("target(wildcard, red)");
  std::printf("matches: %zu\n", kb.filter(selective).inAll.size());  // builds the index once
  constexpr std::size_t kQueries = 2000;
  bench::Case c{"KnowledgeBase::filter, 10 of 10^6 match", "linear scan of the model", 0, 0};
  c.nsPerOp = bench::measure(
      [&] {
        for (std::size_t i = 0; i < kQueries; ++i) {
          sink = sink + kb.filter(selective).inAll.size();
        }
      },
      kQueries);
  c.peerNsPerOp = scan(model, selective);
  table.add(c);

  // For the record: a template inside the big signature pays for that signature's atoms.
  const auto inBig = kb::FilterQuery::parse("at(42, wildcard)");
  bench::Case big{"KnowledgeBase::filter, 1 of 999,990 at/2", "linear scan of the model", 0, 0};
  big.nsPerOp = bench::measure([&] { sink = sink + kb.filter(inBig).inAll.size(); }, 1, 5);
  big.peerNsPerOp = scan(model, inBig);
  table.add(big);

  bench::Case index{"index 10^6 atoms by signature (once per solve)", "", 0, 0};
  index.nsPerOp =
      bench::measure([&] { sink = sink + kb::IndexedModel(model).symbols().size(); }, 1, 3);
  table.add(index);
  table.report(bench::outputDir(argc, argv));
  std::printf("filter latency %.1f us (goal <= 100 us)\n", c.nsPerOp / 1000);
  return 0;
}
