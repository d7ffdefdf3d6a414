// Query latency of the ConceptNet store built from ../shared/conceptnet, and the searches.
//   build/bin/bench/cn_query [OUTDIR]
// Rel(c,_) through the C++ API as a user calls it (the default query: one page of 20 edges, as
// ConceptNet's API), and every edge (limit 0), against two peers measured in the same run: the
// same page by a bare SQL statement on ids resolved beforehand (what the store could do at best),
// and the same query through our ConceptNet-compatible REST server over loopback (what a
// ConceptNet client, like the thesis's robots, pays; its default page is 20 as well).
// Algorithm 2 (cup, room) and Algorithm 3 (thirsty) in full.
// The store is opened read-only, as `cn query` and `cn serve` open it: such a store keeps the read
// transaction of a query alone for the next one (LingeringRead, docs/formats/conceptnet.md), so
// "alone" means one call with no ReadSession around it; the bare-SQL peer's "alone" starts a
// transaction per statement (SQLite's autocommit).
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
#include "knowteam/commonsense/ConceptUri.hpp"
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
  // --reuse: keep the store of an earlier run (and keep it after this one); --profile: only the
  // default Rel(c,_) queries, 50 rounds, for perf record.
  bool reuse = false;
  bool profile = false;
  for (int i = 2; i < argc; ++i) {
    reuse = reuse || std::string(argv[i]) == "--reuse";
    profile = profile || std::string(argv[i]) == "--profile";
  }
  const bool build = !reuse || !std::filesystem::exists(db);
  if (build) {
    std::filesystem::remove(db);
  }
  const std::string shared = std::string(KNOWTEAM_SHARED_DIR) + "/conceptnet/";
  if (build) {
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
  if (profile) {
    const auto session = store.readSession();
    for (int round = 0; round < 50; ++round) {
      for (std::size_t i = 0; i < n; ++i) {
        sink = sink + store.query(cs::EdgeQuery::relFrom(pairs[i].first, pairs[i].second)).size();
      }
    }
    return 0;
  }

  std::vector<std::size_t> sizes(n);
  auto everyEdge = [&](std::size_t i) {
    sizes[i] = store
                   .query(cs::EdgeQuery::relFrom(pairs[i].first, pairs[i].second)
                              .withLimit(cs::EdgeQuery::kNoLimit))
                   .size();
  };
  auto defaultQuery = [&](std::size_t i) {
    sink = sink + store.query(cs::EdgeQuery::relFrom(pairs[i].first, pairs[i].second)).size();
  };

  // Peer 1: bare SQL on ids resolved beforehand, on a connection of its own with the store's
  // memory map: the term's root, and the concept's id when the URI names a sense (the query then
  // matches that sense only, where ours also matches the senses below it).
  sqlite3* raw = nullptr;
  sqlite3_open_v2(db.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_exec(raw, "PRAGMA mmap_size = 4294967296", nullptr, nullptr, nullptr);
  struct Resolved {
    std::int64_t root, id, rel;
  };
  std::vector<Resolved> ids;
  {
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(raw,
                       "SELECT (SELECT min(id) FROM concepts WHERE term = ?1), "
                       "(SELECT id FROM concepts WHERE uri = ?2 AND ?2 <> ?1), "
                       "(SELECT id FROM relations WHERE uri = ?3)",
                       -1, &s, nullptr);
    for (const auto& [rel, c] : pairs) {
      const auto term = cs::ConceptUri::parse(c)->term();
      sqlite3_bind_text(s, 1, term.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_bind_text(s, 2, c.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_bind_text(s, 3, rel.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_step(s);
      ids.push_back(
          {sqlite3_column_int64(s, 0), sqlite3_column_int64(s, 1), sqlite3_column_int64(s, 2)});
      sqlite3_reset(s);
    }
    sqlite3_finalize(s);
  }
  sqlite3_stmt* bare = nullptr;
  sqlite3_prepare_v2(raw,
                     "SELECT uri, end_id, weight FROM edges WHERE start_root = ?1 AND rel_id = ?2 "
                     "AND (?3 = 0 OR start_id = ?3) ORDER BY weight DESC LIMIT 20",
                     -1, &bare, nullptr);
  auto bareQuery = [&](std::size_t i) {
    sqlite3_bind_int64(bare, 1, ids[i].root);
    sqlite3_bind_int64(bare, 2, ids[i].rel);
    sqlite3_bind_int64(bare, 3, ids[i].id);
    while (sqlite3_step(bare) == SQLITE_ROW) {
      sink = sink + static_cast<std::size_t>(sqlite3_column_bytes(bare, 0));
    }
    sqlite3_reset(bare);
  };

  // Peer 2: the REST server over loopback.
  cs::RestServer server(db);
  const int port = server.bind("127.0.0.1", 0);
  std::thread serving([&] { server.run(); });
  httplib::Client client("127.0.0.1", port);
  client.set_keep_alive(true);
  client.set_tcp_nodelay(true);
  const std::size_t restN = std::min<std::size_t>(n, 500);
  auto restQuery = [&](std::size_t i) {
    const auto path = "/query?start=" + pairs[i].second + "&rel=" + pairs[i].first;
    const auto r = client.Get(path.c_str());
    sink = sink + (r ? r->body.size() : 0);
  };

  cs::TypicalLocationSearch locations(store);
  std::size_t rooms = 0;
  cs::SearchOptions exact;
  exact.normalised = false;
  cs::TypicalLocationSearch exactLocations(store, exact);
  cs::AssistanceSearch assist(store);
  std::size_t assists = 0;

  // Each case is measured in three rounds (all cases of round 1, then of round 2, ...).
  enum Case {
    kDefault,
    kDefaultCpu,
    kSession,
    kSessionCpu,
    kEvery,
    kBare,
    kBareCpu,
    kBareTxn,
    kRest,
    kAlg2,
    kAlg2Exact,
    kAlg3,
    kCases
  };
  const char* names[kCases] = {"Rel(c,_) API, one query alone (page of 20)",
                               "Rel(c,_) API, one query alone, thread CPU",
                               "Rel(c,_) API, in a ReadSession",
                               "Rel(c,_) API, in a ReadSession, thread CPU",
                               "Rel(c,_) API, every edge (limit 0), alone",
                               "peer: bare SQL, resolved ids, LIMIT 20, alone",
                               "peer: bare SQL, alone, thread CPU",
                               "peer: bare SQL in one transaction",
                               "peer: REST /query over loopback",
                               "Algorithm 2 (cup, room), normalised",
                               "Algorithm 2 (cup, room), exact",
                               "Algorithm 3 (thirsty), normalised"};
  const std::size_t counts[kCases] = {n, n, n, n, n, n, n, n, restN, 50, 50, 20};
  constexpr int kRounds = 3;
  std::vector<Percentiles> results[kCases];
  std::vector<std::string> loads;
  std::vector<double> sessionCpu;  // the last round's, per query, to explain the tail
  for (int round = 0; round < kRounds; ++round) {
    results[kEvery].push_back(percentiles(timeEach(n, everyEdge)));
    results[kDefault].push_back(percentiles(timeEach(n, defaultQuery)));
    results[kDefaultCpu].push_back(percentiles(cpuEach(n, defaultQuery)));
    {
      const auto session = store.readSession();
      results[kSession].push_back(percentiles(timeEach(n, defaultQuery)));
      sessionCpu = cpuEach(n, defaultQuery);
      results[kSessionCpu].push_back(percentiles(sessionCpu));
    }
    results[kBare].push_back(percentiles(timeEach(n, bareQuery)));
    results[kBareCpu].push_back(percentiles(cpuEach(n, bareQuery)));
    sqlite3_exec(raw, "BEGIN", nullptr, nullptr, nullptr);
    results[kBareTxn].push_back(percentiles(timeEach(n, bareQuery)));
    sqlite3_exec(raw, "COMMIT", nullptr, nullptr, nullptr);
    results[kRest].push_back(percentiles(timeEach(restN, restQuery)));
    results[kAlg2].push_back(percentiles(
        timeEach(50, [&](std::size_t) { rooms = locations.run("cup", "room").size(); })));
    results[kAlg2Exact].push_back(percentiles(timeEach(
        50, [&](std::size_t) { sink = sink + exactLocations.run("cup", "room").size(); })));
    results[kAlg3].push_back(percentiles(
        timeEach(20, [&](std::size_t) { assists = assist.run("thirsty").assists.size(); })));
    std::string load;
    std::getline(std::ifstream("/proc/loadavg"), load);
    loads.push_back(load);
  }
  server.stop();
  serving.join();
  sqlite3_finalize(bare);
  sqlite3_close(raw);

  std::size_t pageFull = 0;
  std::size_t largest = 0;
  for (const auto size : sizes) {
    pageFull += size >= cs::EdgeQuery::kDefaultLimit ? 1 : 0;
    largest = std::max(largest, size);
  }
  for (int round = 0; round < kRounds; ++round) {
    std::printf("load average after round %d (1, 5, 15 min): %s\n", round + 1,
                loads[static_cast<std::size_t>(round)].c_str());
  }
  std::printf("Rel(c,_) answers: %zu of %zu fill a page of 20; the largest has %zu edges\n",
              pageFull, n, largest);
  std::printf("Algorithm 2 found %zu rooms, Algorithm 3 %zu assists\n", rooms, assists);
  {
    // The tail: the slowest 1 % of the queries in a ReadSession (thread CPU time, last round).
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) {
      order[i] = i;
    }
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return sessionCpu[a] > sessionCpu[b]; });
    const std::size_t tail = std::max<std::size_t>(1, n / 100);
    double tailSize = 0, allSize = 0;
    std::size_t tailFull = 0;
    for (std::size_t i = 0; i < n; ++i) {
      allSize += static_cast<double>(std::min(sizes[i], cs::EdgeQuery::kDefaultLimit));
    }
    for (std::size_t k = 0; k < tail; ++k) {
      const auto i = order[k];
      tailSize += static_cast<double>(std::min(sizes[i], cs::EdgeQuery::kDefaultLimit));
      tailFull += sizes[i] >= cs::EdgeQuery::kDefaultLimit ? 1 : 0;
    }
    std::printf(
        "slowest 1 %% (%zu queries, ReadSession CPU): %.1f edges per page on average "
        "(all queries: %.1f), %zu full pages; slowest:",
        tail, tailSize / static_cast<double>(tail), allSize / static_cast<double>(n), tailFull);
    for (std::size_t k = 0; k < std::min<std::size_t>(5, tail); ++k) {
      const auto i = order[k];
      std::printf(" %s(%s) %zu edges %.0f us;", pairs[i].first.c_str(), pairs[i].second.c_str(),
                  sizes[i], sessionCpu[i] / 1e3);
    }
    std::printf("\n");
  }
  std::printf("\n%-46s %6s %21s %21s %10s\n", "latency in us, 3 rounds", "n", "p50 best / median",
              "p99 best / median", "mean med");
  // Best and median of each percentile over the rounds.
  auto best = [&](Case c, double Percentiles::*field) {
    double b = results[c][0].*field;
    for (const auto& p : results[c]) {
      b = std::min(b, p.*field);
    }
    return b;
  };
  auto median = [&](Case c, double Percentiles::*field) {
    std::vector<double> v;
    for (const auto& p : results[c]) {
      v.push_back(p.*field);
    }
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  for (int c = 0; c < kCases; ++c) {
    const auto k = static_cast<Case>(c);
    std::printf("%-46s %6zu %10.1f / %8.1f %10.1f / %8.1f %10.1f\n", names[c], counts[c],
                best(k, &Percentiles::p50) / 1e3, median(k, &Percentiles::p50) / 1e3,
                best(k, &Percentiles::p99) / 1e3, median(k, &Percentiles::p99) / 1e3,
                median(k, &Percentiles::mean) / 1e3);
  }
  std::printf("\n");

  bench::Table table("cn_query");
  auto pair = [&](const char* name, Case c, double Percentiles::*f, const char* peer, Case pc,
                  double Percentiles::*pf) {
    table.add({name, peer, median(c, f), median(pc, pf)});
  };
  pair("Rel(c,_) alone p50 (median of 3)", kDefault, &Percentiles::p50, "bare SQL alone p50", kBare,
       &Percentiles::p50);
  pair("Rel(c,_) alone p99", kDefault, &Percentiles::p99, "bare SQL alone p99", kBare,
       &Percentiles::p99);
  pair("Rel(c,_) alone CPU p99", kDefaultCpu, &Percentiles::p99, "bare SQL alone CPU p99", kBareCpu,
       &Percentiles::p99);
  pair("Rel(c,_) ReadSession p50", kSession, &Percentiles::p50, "bare SQL in a transaction p50",
       kBareTxn, &Percentiles::p50);
  pair("Rel(c,_) ReadSession p99", kSession, &Percentiles::p99, "bare SQL in a transaction p99",
       kBareTxn, &Percentiles::p99);
  pair("Rel(c,_) ReadSession CPU p99", kSessionCpu, &Percentiles::p99, "Rel(c,_) alone CPU p99",
       kDefaultCpu, &Percentiles::p99);
  pair("Rel(c,_) alone p50", kDefault, &Percentiles::p50, "REST /query loopback p50", kRest,
       &Percentiles::p50);
  pair("Rel(c,_) every edge p99", kEvery, &Percentiles::p99, "Rel(c,_) default page p99", kDefault,
       &Percentiles::p99);
  pair("Algorithm 2 (cup, room) p50", kAlg2, &Percentiles::p50, "Algorithm 2 exact p50", kAlg2Exact,
       &Percentiles::p50);
  table.add({"Algorithm 2 (cup, room) p99", "", median(kAlg2, &Percentiles::p99), 0});
  table.add({"Algorithm 3 (thirsty) p50", "", median(kAlg3, &Percentiles::p50), 0});
  const double relP99 = median(kDefault, &Percentiles::p99) / 1e3;
  table.goal("Rel(c,_) p99 <= 50 us, one query alone (median of the rounds, us)", relP99 <= 50,
             relP99);
  const double alg2P99 = median(kAlg2, &Percentiles::p99) / 1e6;
  table.goal("Algorithm 2 (cup, room) <= 10 ms (p99, median of the rounds, ms)", alg2P99 <= 10,
             alg2P99);
  table.report(out);
  if (!reuse) {
    std::filesystem::remove(db);
  }
  return 0;
}
