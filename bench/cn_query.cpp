// Query latency of the ConceptNet store built from ../shared/conceptnet, and the searches.
//   build/bin/bench/cn_query [OUTDIR]
// Rel(c,_) through the C++ API against two peers measured in the same run: the same rows by a
// bare SQL statement on ids resolved beforehand (what the store could do at best), and the same
// query through our ConceptNet-compatible REST server over loopback (what a ConceptNet client,
// like the thesis's robots, pays). Algorithm 2 (cup, room) and Algorithm 3 (thirsty) in full.
#include <httplib.h>
#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#include "BenchTable.hpp"
#include "knowteam/commonsense/AssistanceSearch.hpp"
#include "knowteam/commonsense/ConceptStore.hpp"
#include "knowteam/commonsense/DumpImporter.hpp"
#include "knowteam/commonsense/RestServer.hpp"
#include "knowteam/commonsense/TypicalLocationSearch.hpp"
#include "knowteam/commonsense/WordNetImporter.hpp"

using namespace knowteam;
namespace cs = knowteam::commonsense;
using Clock = std::chrono::steady_clock;

namespace {

struct Percentiles {
  double p50 = 0, p99 = 0, mean = 0;
};

Percentiles percentiles(std::vector<double> ns) {
  std::sort(ns.begin(), ns.end());
  Percentiles p;
  p.p50 = ns[ns.size() / 2];
  p.p99 = ns[std::min(ns.size() - 1, ns.size() * 99 / 100)];
  for (double v : ns) {
    p.mean += v / static_cast<double>(ns.size());
  }
  return p;
}

template <typename F>
std::vector<double> timeEach(std::size_t n, F&& f) {
  std::vector<double> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto start = Clock::now();
    f(i);
    out.push_back(std::chrono::duration<double, std::nano>(Clock::now() - start).count());
  }
  return out;
}

volatile std::size_t sink = 0;

}  // namespace

int main(int argc, char** argv) {
  const auto out = bench::outputDir(argc, argv);
  std::filesystem::create_directories(out);
  const auto db = out / "cn_query.db";
  std::filesystem::remove(db);
  const std::string shared = std::string(KNOWTEAM_SHARED_DIR) + "/conceptnet/";
  {
    cs::ConceptStore store(db);
    for (const auto* f : {"household.csv", "format-sample-assertions.csv",
                          "raw/usc-isi-i2__kgtk/tests/data/conceptnet.csv",
                          "raw/BinWang28__InductivE/dataset_only/CN-100K/train.txt",
                          "raw/BinWang28__InductivE/dataset_only/CN-100K/valid.txt",
                          "raw/BinWang28__InductivE/dataset_only/CN-100K/test.txt"}) {
      cs::importDump(store, shared + f);
    }
    cs::importWordNet(store);
  }
  cs::ConceptStore store(db, cs::ConceptStore::Mode::ReadOnly);
  const auto stats = store.stats();
  std::printf("store: %llu edges, %llu concepts (shared/conceptnet + WordNet)\n",
              static_cast<unsigned long long>(stats.edges),
              static_cast<unsigned long long>(stats.concepts));

  // The (relation, concept) pairs: every start concept of these relations, in store order.
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const auto* rel : {"/r/AtLocation", "/r/UsedFor", "/r/IsA", "/r/HasProperty"}) {
    cs::EdgeQuery q;
    q.rel = rel;
    q.limit = 1000;
    for (const auto& e : store.query(q)) {
      pairs.emplace_back(rel, e.start);
    }
  }
  const std::size_t n = pairs.size();

  std::vector<std::size_t> sizes(n);
  const auto apiTimes = timeEach(n, [&](std::size_t i) {
    sizes[i] = store.query(cs::EdgeQuery::relFrom(pairs[i].first, pairs[i].second)).size();
  });
  const auto api = percentiles(apiTimes);
  // The same latencies for answers of at most 20 edges (what a search step usually gets).
  std::vector<double> smallTimes;
  for (std::size_t i = 0; i < n; ++i) {
    if (sizes[i] <= 20) {
      smallTimes.push_back(apiTimes[i]);
    }
  }
  const auto small = percentiles(smallTimes);

  // Peer 1: bare SQL on ids resolved beforehand.
  sqlite3* raw = nullptr;
  sqlite3_open_v2(db.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr);
  std::vector<std::pair<std::int64_t, std::int64_t>> ids;
  {
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(raw,
                       "SELECT (SELECT id FROM concepts WHERE uri = ?), "
                       "(SELECT id FROM relations WHERE uri = ?)",
                       -1, &s, nullptr);
    for (const auto& [rel, c] : pairs) {
      sqlite3_bind_text(s, 1, c.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_bind_text(s, 2, rel.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_step(s);
      ids.emplace_back(sqlite3_column_int64(s, 0), sqlite3_column_int64(s, 1));
      sqlite3_reset(s);
    }
    sqlite3_finalize(s);
  }
  sqlite3_stmt* bare = nullptr;
  sqlite3_prepare_v2(raw,
                     "SELECT uri, end_id, weight FROM edges WHERE start_id = ? AND rel_id = ? "
                     "ORDER BY weight DESC",
                     -1, &bare, nullptr);
  const auto sql = percentiles(timeEach(n, [&](std::size_t i) {
    sqlite3_bind_int64(bare, 1, ids[i].first);
    sqlite3_bind_int64(bare, 2, ids[i].second);
    while (sqlite3_step(bare) == SQLITE_ROW) {
      sink = sink + static_cast<std::size_t>(sqlite3_column_bytes(bare, 0));
    }
    sqlite3_reset(bare);
  }));
  sqlite3_finalize(bare);
  sqlite3_close(raw);

  // Peer 2: the REST server over loopback.
  cs::RestServer server(db);
  const int port = server.bind("127.0.0.1", 0);
  std::thread serving([&] { server.run(); });
  httplib::Client client("127.0.0.1", port);
  client.set_keep_alive(true);
  client.set_tcp_nodelay(true);
  const std::size_t restN = std::min<std::size_t>(n, 500);
  const auto rest = percentiles(timeEach(restN, [&](std::size_t i) {
    const auto path = "/query?start=" + pairs[i].second + "&rel=" + pairs[i].first + "&limit=1000";
    const auto r = client.Get(path.c_str());
    sink = sink + (r ? r->body.size() : 0);
  }));
  server.stop();
  serving.join();

  // The searches.
  cs::TypicalLocationSearch locations(store);
  std::size_t rooms = 0;
  const auto alg2 =
      percentiles(timeEach(50, [&](std::size_t) { rooms = locations.run("cup", "room").size(); }));
  cs::SearchOptions exact;
  exact.normalised = false;
  cs::TypicalLocationSearch exactLocations(store, exact);
  const auto alg2exact = percentiles(
      timeEach(50, [&](std::size_t) { sink = sink + exactLocations.run("cup", "room").size(); }));
  cs::AssistanceSearch assist(store);
  std::size_t assists = 0;
  const auto alg3 = percentiles(
      timeEach(20, [&](std::size_t) { assists = assist.run("thirsty").assists.size(); }));

  std::printf("\n%-48s %8s %12s %12s %12s\n", "latency", "n", "p50 us", "p99 us", "mean us");
  auto row = [](const char* name, std::size_t count, const Percentiles& p) {
    std::printf("%-48s %8zu %12.1f %12.1f %12.1f\n", name, count, p.p50 / 1e3, p.p99 / 1e3,
                p.mean / 1e3);
  };
  row("Rel(c,_) C++ API", n, api);
  row("Rel(c,_) C++ API, answers of <= 20 edges", smallTimes.size(), small);
  row("Rel(c,_) bare SQL on resolved ids (peer)", n, sql);
  row("Rel(c,_) REST /query over loopback (peer)", restN, rest);
  row("Algorithm 2 (cup, room), normalised", 50, alg2);
  row("Algorithm 2 (cup, room), exact", 50, alg2exact);
  row("Algorithm 3 (thirsty), normalised", 20, alg3);
  std::printf("Algorithm 2 found %zu rooms, Algorithm 3 %zu assists\n\n", rooms, assists);

  bench::Table table("cn_query");
  table.add({"Rel(c,_) C++ API p50", "bare SQL on resolved ids p50", api.p50, sql.p50});
  table.add({"Rel(c,_) C++ API p99", "bare SQL on resolved ids p99", api.p99, sql.p99});
  table.add({"Rel(c,_) C++ API p50", "REST /query loopback p50", api.p50, rest.p50});
  table.add({"Rel(c,_) <= 20 edges p99", "", small.p99, 0});
  table.add({"Algorithm 2 (cup, room) p50", "Algorithm 2 exact p50", alg2.p50, alg2exact.p50});
  table.add({"Algorithm 2 (cup, room) p99", "", alg2.p99, 0});
  table.add({"Algorithm 3 (thirsty) p50", "", alg3.p50, 0});
  table.report(out);
  std::filesystem::remove(db);
  return 0;
}
