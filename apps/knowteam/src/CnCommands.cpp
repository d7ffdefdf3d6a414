// knowteam cn ...: the ConceptNet store from the command line.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <unistd.h>

#include "CnOutput.hpp"
#include "Commands.hpp"
#include "knowteam/commonsense/AssistanceSearch.hpp"
#include "knowteam/commonsense/ConceptNetJson.hpp"
#include "knowteam/commonsense/ConceptStore.hpp"
#include "knowteam/commonsense/DumpImporter.hpp"
#include "knowteam/commonsense/RestServer.hpp"
#include "knowteam/commonsense/TypicalLocationSearch.hpp"
#include "knowteam/commonsense/WordNetImporter.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::cli {

namespace {

namespace cs = knowteam::commonsense;
using Clock = std::chrono::steady_clock;

constexpr const char* kDefaultDb = "conceptnet.db";
constexpr std::size_t kShownProblems = 20;

struct ImportArgs {
  std::vector<std::string> files;
  std::string db = kDefaultDb;
  std::vector<std::string> languages;
  std::vector<std::string> relations;
  double minWeight = 0;
  std::string format = "auto";
  bool quiet = false;
  std::string wordnetDir = "/usr/share/wordnet";
};

cs::ImportOptions importOptions(const ImportArgs& a, ProgressBar* bar) {
  cs::ImportOptions o;
  o.languages = {a.languages.begin(), a.languages.end()};
  o.relations = {a.relations.begin(), a.relations.end()};
  o.minWeight = a.minWeight;
  o.format = a.format == "dump"      ? cs::DumpFormat::Dump
             : a.format == "triples" ? cs::DumpFormat::Triples
                                     : cs::DumpFormat::Auto;
  if (bar != nullptr) {
    o.progress = [bar](const cs::ImportProgress& p) { bar->update(p); };
  }
  return o;
}

void printReport(const cs::ImportReport& r, double seconds) {
  std::cout << r.file << ": " << r.lines << " lines (" << cs::toString(r.format) << "), added "
            << r.added << ", already present " << r.duplicates << ", filtered " << r.filtered
            << ", malformed " << r.malformed;
  if (seconds > 0) {
    std::printf(" in %.2f s (%.0f lines/s)", seconds, static_cast<double>(r.lines) / seconds);
  }
  std::cout << "\n";
  for (std::size_t i = 0; i < r.problems.size() && i < kShownProblems; ++i) {
    std::cerr << r.file << ":" << r.problems[i].line << ": skipped: " << r.problems[i].message
              << "\n";
  }
  if (r.malformed > kShownProblems) {
    std::cerr << r.file << ": ... and " << (r.malformed - kShownProblems)
              << " more malformed lines\n";
  }
}

void runImport(const ImportArgs& a) {
  cs::ConceptStore store(a.db);
  for (const auto& file : a.files) {
    ProgressBar bar(file, !a.quiet && ::isatty(STDERR_FILENO));
    const auto start = Clock::now();
    const auto report = cs::importDump(store, file, importOptions(a, &bar));
    bar.finish();
    printReport(report, std::chrono::duration<double>(Clock::now() - start).count());
  }
}

void runImportWordNet(const ImportArgs& a) {
  cs::ConceptStore store(a.db);
  ProgressBar bar("WordNet", !a.quiet && ::isatty(STDERR_FILENO));
  const auto start = Clock::now();
  const auto report = cs::importWordNet(store, a.wordnetDir, importOptions(a, &bar));
  bar.finish();
  printReport(report, std::chrono::duration<double>(Clock::now() - start).count());
}

void runStats(const std::string& db) {
  cs::ConceptStore store(db, cs::ConceptStore::Mode::ReadOnly);
  const auto s = store.stats();
  std::cout << "store:     " << db << " (" << s.fileBytes / 1024 << " KiB)\n";
  std::cout << "edges:     " << s.edges << "\n";
  std::cout << "concepts:  " << s.concepts << "\n";
  auto list = [](const char* title, const auto& items) {
    std::cout << title << "\n";
    for (const auto& [name, n] : items) {
      std::printf("  %-40s %12llu\n", name.empty() ? "(none)" : name.c_str(),
                  static_cast<unsigned long long>(n));
    }
  };
  list("relations:", s.relations);
  list("datasets:", s.datasets);
  list("languages (of start concepts):", s.languages);
  std::cout << "imports:\n";
  for (const auto& i : s.imports) {
    std::cout << "  " << i.finishedAt << " " << i.format << " " << i.source << ": added " << i.added
              << ", already present " << i.duplicates << ", filtered " << i.filtered
              << ", malformed " << i.malformed << "\n";
  }
}

struct QueryArgs {
  std::string db = kDefaultDb;
  std::string thesis;
  cs::EdgeQuery query;
  bool json = false;
};

void runQuery(QueryArgs a) {
  cs::ConceptStore store(a.db, cs::ConceptStore::Mode::ReadOnly);
  cs::EdgeQuery q = a.query;
  if (!a.thesis.empty()) {
    auto parsed = cs::EdgeQuery::parse(a.thesis);
    parsed.limit = q.limit;
    parsed.offset = q.offset;
    parsed.normalised = q.normalised;
    q = parsed;
  }
  const auto edges = store.query(q);
  if (a.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& e : edges) {
      out.push_back(cs::edgeJson(e));
    }
    std::cout << out.dump(2) << "\n";
    return;
  }
  printEdges(std::cout, edges);
  if (q.limit != cs::EdgeQuery::kNoLimit && edges.size() == q.limit) {
    std::cout << "(a page of " << q.limit << "; --offset " << q.offset + q.limit
              << " for the next, --limit 0 for all)\n";
  }
}

struct ServeArgs {
  std::string db = kDefaultDb;
  std::string host = "127.0.0.1";
  int port = 8084;
};

cs::RestServer* activeServer = nullptr;  // only for the signal handler of this process

void runServe(const ServeArgs& a) {
  cs::RestServer server(a.db, Logger("cn-serve", std::make_shared<StreamSink>()));
  const int port = server.bind(a.host, a.port);
  std::cout << "serving " << a.db << " on http://" << a.host << ":" << port
            << "/query (Ctrl-C stops)" << std::endl;
  activeServer = &server;
  std::signal(SIGINT, [](int) {
    if (activeServer != nullptr) {
      activeServer->stop();
    }
  });
  std::signal(SIGTERM, [](int) {
    if (activeServer != nullptr) {
      activeServer->stop();
    }
  });
  server.run();
  activeServer = nullptr;
}

struct SearchArgs {
  std::string db = kDefaultDb;
  std::string object;
  std::string locationType;
  std::size_t depth = 2;
  bool exact = false;
  std::size_t paths = 1;
};

void runLocations(const SearchArgs& a) {
  cs::ConceptStore store(a.db, cs::ConceptStore::Mode::ReadOnly);
  cs::SearchOptions options;
  options.normalised = !a.exact;
  cs::TypicalLocationSearch search(store, options);
  printFindings(std::cout, search.run(a.object, a.locationType, a.depth), a.paths);
}

void runAssist(const SearchArgs& a) {
  cs::ConceptStore store(a.db, cs::ConceptStore::Mode::ReadOnly);
  cs::SearchOptions options;
  options.normalised = !a.exact;
  cs::AssistanceSearch search(store, options);
  const auto result = search.run(a.object);
  std::cout << "activities:\n";
  printFindings(std::cout, result.activities, a.paths);
  std::cout << "assisting actions or objects:\n";
  printFindings(std::cout, result.assists, a.paths);
}

}  // namespace

void addCnCommands(CLI::App& app) {
  auto* cn = app.add_subcommand("cn", "Commonsense knowledge: the ConceptNet 5 store (SQLite)");
  cn->require_subcommand(1);

  auto imp = std::make_shared<ImportArgs>();
  auto addFilters = [](CLI::App* cmd, ImportArgs& a) {
    cmd->add_option("--db", a.db, "Store file (created when missing)")->capture_default_str();
    cmd->add_option("--lang", a.languages, "Keep edges whose both ends are in this language");
    cmd->add_option("--rel", a.relations, "Keep only this relation (AtLocation or /r/AtLocation)");
    cmd->add_option("--min-weight", a.minWeight, "Keep only edges of at least this weight");
    cmd->add_flag("--quiet", a.quiet, "No progress bar");
  };
  auto* import = cn->add_subcommand(
      "import", "Import ConceptNet dumps (.csv or .csv.gz) or CN-100K triples into the store");
  import->add_option("files", imp->files, "Dump files: uri rel start end json, or rel head tail")
      ->required()
      ->check(CLI::ExistingFile);
  addFilters(import, *imp);
  import->add_option("--format", imp->format, "auto, dump or triples")
      ->check(CLI::IsMember({"auto", "dump", "triples"}))
      ->capture_default_str();
  import->callback([imp] { runImport(*imp);
});

auto wn = std::make_shared<ImportArgs>();
auto* wordnet = cn->add_subcommand(
    "import-wordnet", "Import WordNet 3.0 (Debian's wordnet-base) as IsA/Synonym/Antonym/PartOf");
addFilters(wordnet, *wn);
wordnet->add_option("--dir", wn->wordnetDir, "WordNet database directory")->capture_default_str();
wordnet->callback([wn] { runImportWordNet(*wn); });

auto statsDb = std::make_shared<std::string>(kDefaultDb);
auto* stats = cn->add_subcommand("stats", "Counts of edges, concepts, relations, imports");
stats->add_option("--db", *statsDb, "Store file")->capture_default_str();
stats->callback([statsDb] { runStats(*statsDb); });

auto qa = std::make_shared<QueryArgs>();
auto* query = cn->add_subcommand(
    "query", "Edges by the thesis's query types or ConceptNet's /query parameters");
query->add_option("query", qa->thesis,
                  "cup | *(cup, table) | AtLocation(_, cup) | AtLocation(cup, _) | "
                  "AtLocation(cup, table) | AtLocation(cup)");
query->add_option("--db", qa->db, "Store file")->capture_default_str();
query->add_option("--start", qa->query.start, "Start concept");
query->add_option("--end", qa->query.end, "End concept");
query->add_option("--rel", qa->query.rel, "Relation");
query->add_option("--node", qa->query.node, "Concept at either end");
query->add_option("--other", qa->query.other, "With --node: the concept at the other end");
query
    ->add_option("--limit", qa->query.limit,
                 "At most this many edges, as ConceptNet's API pages them (0: all)")
    ->capture_default_str();
query->add_option("--offset", qa->query.offset, "Skip this many edges");
query->add_flag("--normalised", qa->query.normalised,
                "Match concepts by normal form (forks = fork, your own kitchen = kitchen)");
query->add_flag("--json", qa->json, "ConceptNet's JSON edges");
query->callback([qa] { runQuery(*qa); });

auto sa = std::make_shared<ServeArgs>();
auto* serve = cn->add_subcommand("serve", "Answer ConceptNet's REST API (/query, /c/...)");
serve->add_option("--db", sa->db, "Store file")->capture_default_str();
serve->add_option("--host", sa->host, "Address to listen on")->capture_default_str();
serve->add_option("--port", sa->port, "Port (0: any free port)")->capture_default_str();
serve->callback([sa] { runServe(*sa); });

auto la = std::make_shared<SearchArgs>();
auto* locations = cn->add_subcommand(
    "locations", "Typical locations of an object type (thesis Algorithm 2), with their paths");
locations->add_option("object", la->object, "Object type, e.g. cup")->required();
locations->add_option("type", la->locationType, "Location type, e.g. room")->required();
locations->add_option("--db", la->db, "Store file")->capture_default_str();
locations->add_option("--depth", la->depth, "Most AtLocation edges on a path")
    ->capture_default_str();
locations->add_option("--paths", la->paths, "Paths to show per location")->capture_default_str();
locations->add_flag("--exact", la->exact, "Compare concepts exactly, not by normal form");
locations->callback([la] { runLocations(*la); });

auto aa = std::make_shared<SearchArgs>();
auto* assist = cn->add_subcommand(
    "assist", "Actions or objects that help with a human condition (thesis Algorithm 3)");
assist->add_option("condition", aa->object, "Human condition, e.g. thirsty")->required();
assist->add_option("--db", aa->db, "Store file")->capture_default_str();
assist->add_option("--paths", aa->paths, "Paths to show per concept")->capture_default_str();
assist->add_flag("--exact", aa->exact, "Compare concepts exactly, not by normal form");
assist->callback([aa] { runAssist(*aa); });

addCnAspCommand(*cn);
}  // namespace knowteam::cli

}  // namespace knowteam::cli
