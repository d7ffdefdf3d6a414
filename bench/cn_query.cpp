// Query latency of the ConceptNet store built from ../shared/conceptnet, and the searches.
//   build/bin/bench/cn_query [OUTDIR]
// Rel(c,_) through the C++ API as a user calls it (the default query: one page of 20 edges, as
// ConceptNet's API), and every edge (limit 0), against two peers measured in the same run: the
// same page by a bare SQL statement on ids resolved beforehand (what the store could do at best),
// and the same query through our ConceptNet-compatible REST server over loopback (what a
// ConceptNet client, like the thesis's robots, pays; its default page is 20 as well).
// Algorithm 2 (cup, room) and Algorithm 3 (thirsty) in full.
#include <httplib.h>
#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <thread>
#include <time.h>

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

double threadCpuNs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e9 + static_cast<double>(t.tv_nsec);
}

// The CPU time of this thread for each call: what a call costs without the time the scheduler
// gave other processes (on a loaded machine the wall-clock p99 is mostly that). Reading the
// clock costs well under a microsecond, included.
template <typename F>
std::vector<double> cpuEach(std::size_t n, F&& f) {
  std::vector<double> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double start = threadCpuNs();
    f(i);
    out.push_back(threadCpuNs() - start);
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
  const auto apiAll = percentiles(timeEach(n, [&](std::size_t i) {
    sizes[i] = store
                   .query(cs::EdgeQuery::relFrom(pairs[i].first, pairs[i].second)
                              .withLimit(cs::EdgeQuery::kNoLimit))
                   .size();
  }));
  std::size_t pageFull = 0;
  std::size_t largest = 0;
  for (const auto size : sizes) {
    pageFull += size >= cs::EdgeQuery::kDefaultLimit ? 1 : 0;
    largest = std::max(largest, size);
  }
  // The default query last, so that it does not profit from a cache the other one warmed less.
  auto defaultQuery = [&](std::size_t i) {
    sink = sink + store.query(cs::EdgeQuery::relFrom(pairs[i].first, pairs[i].second)).size();
  };
  const auto api = percentiles(timeEach(n, defaultQuery));
  const auto apiCpu = percentiles(cpuEach(n, defaultQuery));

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
                     "ORDER BY weight DESC LIMIT 20",
                     -1, &bare, nullptr);
  auto bareQuery = [&](std::size_t i) {
    sqlite3_bind_int64(bare, 1, ids[i].first);
    sqlite3_bind_int64(bare, 2, ids[i].second);
    while (sqlite3_step(bare) == SQLITE_ROW) {
      sink = sink + static_cast<std::size_t>(sqlite3_column_bytes(bare, 0));
    }
    sqlite3_reset(bare);
  };
  const auto sql = percentiles(timeEach(n, bareQuery));
  const auto sqlCpu = percentiles(cpuEach(n, bareQuery));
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
    const auto path = "/query?start=" + pairs[i].second + "&rel=" + pairs[i].first;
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

  std::string load;
  std::getline(std::ifstream("/proc/loadavg"), load);
  std::printf("\nload average (1, 5, 15 min): %s\n", load.c_str());
  std::printf("Rel(c,_) answers: %zu of %zu fill a page of 20; the largest has %zu edges\n",
              pageFull, n, largest);
  std::printf("\n%-48s %8s %12s %12s %12s\n", "latency", "n", "p50 us", "p99 us", "mean us");
  auto row = [](const char* name, std::size_t count, const Percentiles& p) {
    std::printf("%-48s %8zu %12.1f %12.1f %12.1f\n", name, count, p.p50 / 1e3, p.p99 / 1e3,
                p.mean / 1e3);
  };
  row("Rel(c,_) C++ API, default query (page of 20)", n, api);
  row("Rel(c,_) C++ API, every edge (limit 0)", n, apiAll);
  row("Rel(c,_) bare SQL on resolved ids, LIMIT 20 (peer)", n, sql);
  row("Rel(c,_) C++ API, default query, thread CPU time", n, apiCpu);
  row("Rel(c,_) bare SQL LIMIT 20 (peer), thread CPU time", n, sqlCpu);
  row("Rel(c,_) REST /query over loopback (peer)", restN, rest);
  row("Algorithm 2 (cup, room), normalised", 50, alg2);
  row("Algorithm 2 (cup, room), exact", 50, alg2exact);
  row("Algorithm 3 (thirsty), normalised", 20, alg3);
  std::printf("Algorithm 2 found %zu rooms, Algorithm 3 %zu assists\n\n", rooms, assists);

  bench::Table table("cn_query");
  table.add({"Rel(c,_) C++ API p50", "bare SQL on resolved ids p50", api.p50, sql.p50});
  table.add({"Rel(c,_) C++ API p99", "bare SQL on resolved ids p99", api.p99, sql.p99});
  table.add({"Rel(c,_) C++ API CPU p99", "bare SQL CPU p99", apiCpu.p99, sqlCpu.p99});
  table.add({"Rel(c,_) C++ API p50", "REST /query loopback p50", api.p50, rest.p50});
  table.add({"Rel(c,_) every edge p50", "Rel(c,_) default page p50", apiAll.p50, api.p50});
  table.add({"Rel(c,_) every edge p99", "Rel(c,_) default page p99", apiAll.p99, api.p99});
  table.add({"Algorithm 2 (cup, room) p50", "Algorithm 2 exact p50", alg2.p50, alg2exact.p50});
  table.add({"Algorithm 2 (cup, room) p99", "", alg2.p99, 0});
  table.add({"Algorithm 3 (thirsty) p50", "", alg3.p50, 0});
  table.report(out);
  std::filesystem::remove(db);
  return 0;
}
