#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <zlib.h>

#include "TestData.hpp"
#include "knowteam/commonsense/ConceptStore.hpp"
#include "knowteam/commonsense/DumpImporter.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::commonsense {
namespace {

using test::ScratchDir;
using test::sharedData;

std::string readAll(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

void gzipTo(const std::string& text, const std::filesystem::path& file) {
  gzFile gz = gzopen(file.c_str(), "wb");
  ASSERT_NE(gz, nullptr);
  ASSERT_EQ(gzwrite(gz, text.data(), static_cast<unsigned>(text.size())),
            static_cast<int>(text.size()));
  gzclose(gz);
}

std::vector<std::string> ends(const std::vector<Edge>& edges) {
  std::vector<std::string> out;
  for (const auto& e : edges) {
    out.push_back(e.end);
  }
  return out;
}

bool has(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

TEST(DumpImport, HouseholdCountsMatchTheData) {
  ScratchDir dir("household");
  ConceptStore store(dir / "cn.db");
  const auto report = importDump(store, sharedData("household.csv"));
  EXPECT_EQ(report.format, DumpFormat::Dump);
  EXPECT_EQ(report.lines, 2853u);
  EXPECT_EQ(report.added, 2853u);
  EXPECT_EQ(report.malformed, 0u);
  const auto stats = store.stats();
  EXPECT_EQ(stats.edges, 2853u);
  // SOURCES.md: RelatedTo 1207, AtLocation 544, IsA 273.
  ASSERT_GE(stats.relations.size(), 3u);
  EXPECT_EQ(stats.relations[0], (std::pair<std::string, std::uint64_t>{"/r/RelatedTo", 1207}));
  EXPECT_EQ(stats.relations[1], (std::pair<std::string, std::uint64_t>{"/r/AtLocation", 544}));
  EXPECT_EQ(stats.relations[2], (std::pair<std::string, std::uint64_t>{"/r/IsA", 273}));
  ASSERT_EQ(stats.imports.size(), 1u);
  EXPECT_EQ(stats.imports[0].added, 2853u);
}

TEST(DumpImport, OfficialFixtureWithLanguageFilterAndExternalUrls) {
  ScratchDir dir("fixture");
  ConceptStore store(dir / "cn.db");
  // 764 edges, 82 of them ExternalURL; 96 English-English (SOURCES.md).
  const auto all = importDump(store, sharedData("format-sample-assertions.csv"));
  EXPECT_EQ(all.added, 764u - 82u);
  EXPECT_EQ(all.filtered, 82u);
  ConceptStore english(dir / "en.db");
  ImportOptions options;
  options.languages = {"en"};
  const auto en = importDump(english, sharedData("format-sample-assertions.csv"), options);
  EXPECT_EQ(en.added, 96u);
  // A fixture edge keeps every field of the dump's json.
  const auto wheat = english.query(EdgeQuery::relBetween("AtLocation", "wheat", "field"));
  if (!wheat.empty()) {
    EXPECT_EQ(wheat[0].dataset, "/d/conceptnet/4/en");
  }
  const auto any = english.query(EdgeQuery{});
  ASSERT_FALSE(any.empty());
  EXPECT_FALSE(any[0].license.empty());
  EXPECT_EQ(any[0].sources.front(), '[');
}

TEST(DumpImport, RealDumpHeadWithRelationAndWeightFilters) {
  ScratchDir dir("kgtk");
  const auto file = sharedData("raw/usc-isi-i2__kgtk/tests/data/conceptnet.csv");
  ConceptStore store(dir / "cn.db");
  ImportOptions options;
  options.languages = {"en"};
  const auto report = importDump(store, file, options);
  EXPECT_EQ(report.added, 77u);  // SOURCES.md: 77 English-English lines
  ConceptStore none(dir / "none.db");
  options.relations = {"IsA"};
  EXPECT_EQ(importDump(none, file, options).added, 0u);  // all 100 are Antonym
  ConceptStore heavy(dir / "heavy.db");
  ImportOptions weights;
  weights.minWeight = 1000.0;
  EXPECT_EQ(importDump(heavy, file, weights).added, 0u);
  EXPECT_EQ(importDump(heavy, file, {}).added, 100u);
}

TEST(DumpImport, GzipIsReadLikePlainText) {
  ScratchDir dir("gz");
  gzipTo(readAll(sharedData("household.csv")), dir / "household.csv.gz");
  ConceptStore store(dir / "cn.db");
  std::vector<ImportProgress> seen;
  ImportOptions options;
  options.progressEvery = 1000;
  options.progress = [&](const ImportProgress& p) { seen.push_back(p); };
  const auto report = importDump(store, dir / "household.csv.gz", options);
  EXPECT_EQ(report.added, 2853u);
  ASSERT_EQ(seen.size(), 3u);  // lines 1000, 2000 and the end
  EXPECT_EQ(seen.back().lines, 2853u);
  EXPECT_EQ(seen.back().bytesRead, seen.back().fileBytes);
}

TEST(DumpImport, ReimportIsIdempotent) {
  ScratchDir dir("again");
  ConceptStore store(dir / "cn.db");
  importDump(store, sharedData("household.csv"));
  const auto again = importDump(store, sharedData("household.csv"));
  EXPECT_EQ(again.added, 0u);
  EXPECT_EQ(again.duplicates, 2853u);
  EXPECT_EQ(store.stats().edges, 2853u);
  EXPECT_EQ(store.stats().imports.size(), 2u);
}

TEST(DumpImport, MalformedLinesAreReportedWithTheirLineNumberAndSkipped) {
  ScratchDir dir("bad");
  const std::string good =
      "/a/[/r/AtLocation/,/c/en/cup/,/c/en/table/]\t/r/AtLocation\t/c/en/cup\t/c/en/table\t"
      "{\"weight\": 4.0}\n";
  const std::string text =
      good + "/a/[/r/IsA/,/c/en/cup/,/c/en/container/]\t/r/IsA\t/c/en/cup\n" +
      "/a/[/r/IsA/,/c/en/mug/,/c/en/cup/]\t/r/IsA\t/c/en/mug\t/c/en/cup\t{oops\n" + "\n" +
      "/a/[/r/IsA/,/c/en/mug/,/c/en/cup/]\t/r/IsA\tmug\t/c/en/cup\t{}\n" +
      "/a/[/r/IsA/,/c/en/mug/,/c/en/cup/]\t/r/IsA\t/c/en/mug\t/c/en/cup\t"
      "{\"weight\": \"heavy\"}\n" +
      "/a/[/r/IsA/,/c/en/mug/,/c/en/cup/]\t/r/IsA\t/c/en/mug\t/c/en/cup\t"
      "{\"weight\": 2.0}";  // last line without '\n'
  test::writeFile(dir / "dump.csv", text);
  ConceptStore store(dir / "cn.db");
  const auto report = importDump(store, dir / "dump.csv");
  EXPECT_EQ(report.lines, 7u);
  EXPECT_EQ(report.added, 2u);
  EXPECT_EQ(report.malformed, 4u);
  ASSERT_EQ(report.problems.size(), 4u);
  EXPECT_EQ(report.problems[0].line, 2u);
  EXPECT_NE(report.problems[0].message.find("5 tab-separated columns"), std::string::npos);
  EXPECT_EQ(report.problems[1].line, 3u);
  EXPECT_NE(report.problems[1].message.find("not JSON"), std::string::npos);
  EXPECT_EQ(report.problems[2].line, 5u);
  EXPECT_NE(report.problems[2].message.find("'mug' is not a concept URI"), std::string::npos);
  EXPECT_EQ(report.problems[3].line, 6u);
  EXPECT_NE(report.problems[3].message.find("weight is not a number"), std::string::npos);
  EXPECT_EQ(store.query(EdgeQuery::relBetween("IsA", "mug", "cup")).at(0).weight, 2.0);
}

std::string dumpLine(const std::string& start, const std::string& end, const std::string& json) {
  return "/a/[/r/IsA/," + start + "/," + end + "/]\t/r/IsA\t" + start + "\t" + end + "\t" + json +
         "\n";
}

TEST(DumpImport, TheJsonColumnIsReadAsJsonWithoutADocument) {
  ScratchDir dir("json");
  const std::string text =
      // 1: escapes, \u escapes (one a surrogate pair), raw UTF-8, nested sources, unknown keys
      dumpLine("/c/en/mug", "/c/en/cup",
               "{ \"other\": {\"a\": [1, -2.5e3, true, false, null, {}]}, \"surfaceText\": "
               "\"[[a \\\"mug\\\"]] is a caf\\u00e9 \\ud83d\\ude00 cup\\n\", \"surfaceStart\": "
               "\"caf\xc3\xa9\", \"weight\": 2.5E0, \"sources\": [{\"contributor\": \"/s/x\"}], "
               "\"dataset\": \"/d/x\", \"license\": 7 }") +
      dumpLine("/c/en/a", "/c/en/b", "{\"weight\": 1} x") +               // 2: text after it
      dumpLine("/c/en/a", "/c/en/c", "{\"surfaceText\": \"\xc3(\"}") +    // 3: bad UTF-8
      dumpLine("/c/en/a", "/c/en/d", "{\"surfaceText\": \"\\udc00\"}") +  // 4: lone surrogate
      dumpLine("/c/en/a", "/c/en/e", "{\"weight\": 1e400}") +             // 5: not finite
      dumpLine("/c/en/a", "/c/en/f", "[1, 2]") +                          // 6: not an object
      dumpLine("/c/en/a", "/c/en/g", "{\"weight\": 01}") +                // 7: bad number
      dumpLine("/c/en/a", "/c/en/h", "{\"weight\": 1,}") +                // 8: trailing comma
      dumpLine("/c/en/a", "/c/en/i", "{\"dataset\": \"a\x01z\"}") +       // 9: control char
      dumpLine("/c/en/a", "/c/en/j", "{}");                               // 10: all defaults
  test::writeFile(dir / "dump.csv", text);
  ConceptStore store(dir / "cn.db");
  const auto report = importDump(store, dir / "dump.csv");
  EXPECT_EQ(report.added, 2u);
  ASSERT_EQ(report.malformed, 8u);
  ASSERT_EQ(report.problems.size(), 8u);
  const std::vector<std::pair<std::uint64_t, std::string>> expected = {
      {2, "text after the JSON value"},
      {3, "invalid UTF-8"},
      {4, "lone low surrogate"},
      {5, "weight is not finite"},
      {6, "not a JSON object"},
      {7, "expected ','"},
      {8, "expected a key"},
      {9, "control character"}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(report.problems[i].line, expected[i].first) << report.problems[i].message;
    EXPECT_NE(report.problems[i].message.find(expected[i].second), std::string::npos)
        << report.problems[i].message;
  }
  EXPECT_EQ(report.filtered, 0u);
  const auto mug = store.query(EdgeQuery::relBetween("IsA", "mug", "cup"));
  ASSERT_EQ(mug.size(), 1u);
  EXPECT_EQ(mug[0].weight, 2.5);
  EXPECT_EQ(mug[0].surfaceText, "[[a \"mug\"]] is a caf\xc3\xa9 \xf0\x9f\x98\x80 cup\n");
  EXPECT_EQ(mug[0].surfaceStart, "caf\xc3\xa9");
  EXPECT_EQ(mug[0].sources, "[{\"contributor\": \"/s/x\"}]");  // as the dump wrote it
  EXPECT_EQ(mug[0].dataset, "/d/x");
  EXPECT_EQ(mug[0].license, "");  // not a string: as if absent
  const auto plain = store.query(EdgeQuery::relBetween("IsA", "a", "j"));
  ASSERT_EQ(plain.size(), 1u);
  EXPECT_EQ(plain[0].weight, 1.0);
  EXPECT_TRUE(plain[0].sources.empty());
}

TEST(DumpImport, DuplicatesCountOnceIntoEmptyAndFilledStores) {
  ScratchDir dir("dups");
  const auto a = dumpLine("/c/en/mug", "/c/en/cup", "{\"weight\": 2}");
  const auto b = dumpLine("/c/en/cup", "/c/en/container", "{\"weight\": 1}");
  const auto c = dumpLine("/c/en/glass", "/c/en/container", "{\"weight\": 3}");
  test::writeFile(dir / "first.csv", a + b + a);   // an empty store: indexes built at commit
  test::writeFile(dir / "second.csv", b + c + c);  // a filled store: indexes kept up to date
  ConceptStore store(dir / "cn.db");
  const auto first = importDump(store, dir / "first.csv");
  EXPECT_EQ(first.added, 2u);
  EXPECT_EQ(first.duplicates, 1u);
  const auto second = importDump(store, dir / "second.csv");
  EXPECT_EQ(second.added, 1u);
  EXPECT_EQ(second.duplicates, 2u);
  EXPECT_EQ(store.stats().edges, 3u);
  EXPECT_EQ(store.stats().concepts, 4u);
  const auto into = store.query(EdgeQuery::relTo("IsA", "container"));
  ASSERT_EQ(into.size(), 2u);
  EXPECT_EQ(into[0].start, "/c/en/glass");
  EXPECT_EQ(into[1].start, "/c/en/cup");
  ConceptStore again(dir / "cn.db", ConceptStore::Mode::ReadOnly);
  EXPECT_TRUE(again.contains("IsA", "mug", "cup"));
}

TEST(DumpImport, EdgeUrisReadBackAsTheDumpWroteThem) {
  // The store leaves out URIs that follow ConceptNet's rule and keeps the others.
  ScratchDir dir("uris");
  const auto ruled = dumpLine("/c/en/mug", "/c/en/cup", "{\"weight\": 2}");
  const std::string odd =
      "/a/[/r/IsA/,/c/en/cup/n/,/c/en/container/]\t/r/IsA\t/c/en/cup\t/c/en/container\t{}\n";
  test::writeFile(dir / "first.csv", ruled);
  test::writeFile(dir / "second.csv", odd);
  for (const auto* store : {"bulk.db", "filled.db"}) {
    ConceptStore s(dir / store);
    if (std::string(store) == "bulk.db") {
      test::writeFile(dir / "both.csv", ruled + odd);
      importDump(s, dir / "both.csv");  // into an empty store
    } else {
      importDump(s, dir / "first.csv");
      importDump(s, dir / "second.csv");  // into a filled one
    }
    EXPECT_EQ(s.query(EdgeQuery::relFrom("IsA", "mug")).at(0).uri,
              "/a/[/r/IsA/,/c/en/mug/,/c/en/cup/]")
        << store;
    EXPECT_EQ(s.query(EdgeQuery::relTo("IsA", "container")).at(0).uri,
              "/a/[/r/IsA/,/c/en/cup/n/,/c/en/container/]")
        << store;
    EXPECT_EQ(s.query(EdgeQuery::connected("cup").withLimit(0)).size(), 2u) << store;
  }
}

TEST(DumpImport, BulkWritersTakeConceptIdsFromTheImporterOnly) {
  ScratchDir dir("bulk-api");
  ConceptStore store(dir / "cn.db");
  Edge e;
  e.uri = "/a/[/r/IsA/,/c/en/mug/,/c/en/cup/]";
  e.rel = "/r/IsA";
  e.start = "/c/en/mug";
  e.end = "/c/en/cup";
  {
    auto writer = store.writer();
    ASSERT_TRUE(writer.bulk());
    writer.addConcept(1, e.start, e.start, "en", e.start, 1);
    writer.addConcept(2, e.end, e.end, "en", e.end, 2);
    writer.addEdge(e, 1, 2);
    EXPECT_THROW(writer.add(e), StateError);  // its concept ids would not know 1 and 2
    writer.commit();
  }
  auto writer = store.writer();
  EXPECT_FALSE(writer.bulk());
  EXPECT_THROW(writer.addEdge(e, 1, 2), StateError);
  EXPECT_FALSE(writer.add(e));  // already there
  writer.commit();
  EXPECT_EQ(store.query(EdgeQuery::relFrom("IsA", "mug")).at(0).end, "/c/en/cup");
}

TEST(DumpImport, AFailedImportIntoAnEmptyStoreLeavesItEmptyAndUsable) {
  ScratchDir dir("failed-bulk");
  gzipTo(readAll(sharedData("household.csv")), dir / "ok.csv.gz");
  auto bytes = readAll(dir / "ok.csv.gz");
  bytes.resize(bytes.size() * 3 / 4);
  test::writeFile(dir / "cut.csv.gz", bytes);
  {
    ConceptStore store(dir / "cn.db");
    EXPECT_THROW(importDump(store, dir / "cut.csv.gz"), InputError);
    EXPECT_EQ(store.stats().edges, 0u);
    EXPECT_EQ(store.stats().concepts, 0u);
    EXPECT_EQ(importDump(store, dir / "ok.csv.gz").added, 2853u);
    EXPECT_EQ(store.query(EdgeQuery::relFrom("AtLocation", "cup").withLimit(0)).size(), 15u);
  }
  ConceptStore reopened(dir / "cn.db", ConceptStore::Mode::ReadOnly);
  EXPECT_EQ(reopened.query(EdgeQuery::relFrom("AtLocation", "cup")).at(0).end, "/c/en/table");
}

TEST(DumpImport, AGarbageFirstLineDoesNotDecideTheFormat) {
  ScratchDir dir("first");
  test::writeFile(dir / "dump.csv", "x\ty\n" + readAll(sharedData("household.csv")));
  ConceptStore store(dir / "cn.db");
  const auto report = importDump(store, dir / "dump.csv");
  EXPECT_EQ(report.format, DumpFormat::Dump);
  EXPECT_EQ(report.added, 2853u);
  ASSERT_EQ(report.problems.size(), 1u);
  EXPECT_EQ(report.problems[0].line, 1u);
  EXPECT_NE(report.problems[0].message.find("neither a dump line"), std::string::npos);
}

TEST(DumpImport, CorruptGzipChangesNothing) {
  ScratchDir dir("corrupt");
  gzipTo(readAll(sharedData("household.csv")), dir / "ok.csv.gz");
  auto bytes = readAll(dir / "ok.csv.gz");
  bytes.resize(bytes.size() / 2);  // a download cut in half
  test::writeFile(dir / "cut.csv.gz", bytes);
  ConceptStore store(dir / "cn.db");
  importDump(store, sharedData("raw/usc-isi-i2__kgtk/tests/data/conceptnet.csv"));
  try {
    importDump(store, dir / "cut.csv.gz");
    FAIL() << "a truncated .gz was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.csv.gz"), std::string::npos) << e.what();
  }
  EXPECT_EQ(store.stats().edges, 100u);
  EXPECT_EQ(store.stats().imports.size(), 1u);
  EXPECT_THROW(importDump(store, dir / "missing.csv"), InputError);
}

TEST(DumpImport, Cn100kTriples) {
  ScratchDir dir("cn100k");
  ConceptStore store(dir / "cn.db");
  std::uint64_t lines = 0;
  for (const auto* part : {"train.txt", "valid.txt", "test.txt"}) {
    const auto report = importDump(store, test::cn100k(part));
    EXPECT_EQ(report.format, DumpFormat::Triples);
    EXPECT_EQ(report.malformed, 0u);
    lines += report.added + report.duplicates;
  }
  EXPECT_EQ(lines, 102400u);
  const auto cup = store.query(EdgeQuery::relBetween("AtLocation", "cup", "kitchen"));
  ASSERT_EQ(cup.size(), 1u);
  EXPECT_EQ(cup[0].dataset, "/d/cn100k");
  EXPECT_EQ(cup[0].uri, "/a/[/r/AtLocation/,/c/en/cup/,/c/en/kitchen/]");
}

TEST(DumpImport, Li2016LabelsSkipNegatives) {
  ScratchDir dir("li");
  ConceptStore store(dir / "cn.db");
  const auto report = importDump(
      store,
      sharedData("raw/Lorraine333__ACL_CKBC/commonsendata/Eval/conceptnet/new_omcs_dev1.txt"));
  EXPECT_EQ(report.lines, 1200u);
  EXPECT_EQ(report.filtered, 600u);  // half the lines are label 0
  EXPECT_EQ(report.added + report.duplicates, 600u);
}

class HouseholdStore : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir("queries");
    ConceptStore store(*dir_ / "cn.db");
    importDump(store, sharedData("household.csv"));
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  ConceptStore store_{*dir_ / "cn.db", ConceptStore::Mode::ReadOnly};
  static ScratchDir* dir_;
};
ScratchDir* HouseholdStore::dir_ = nullptr;

TEST_F(HouseholdStore, ConceptQuery) {
  const auto edges = store_.query(EdgeQuery::connected("cup").withLimit(EdgeQuery::kNoLimit));
  EXPECT_EQ(edges.size(), 24u + 0u + 0u) << "SOURCES.md: 24 edges on cup";
  for (const auto& e : edges) {
    EXPECT_TRUE(e.start.starts_with("/c/en/cup") || e.end.starts_with("/c/en/cup")) << e.uri;
  }
  for (std::size_t i = 1; i < edges.size(); ++i) {
    EXPECT_GE(edges[i - 1].weight, edges[i].weight);
  }
}

TEST_F(HouseholdStore, WildcardQueryFindsBothDirections) {
  const auto edges = store_.query(EdgeQuery::wildcard("cup", "coffee"));
  ASSERT_FALSE(edges.empty());
  for (const auto& e : edges) {
    const bool forward = e.start == "/c/en/cup" && e.end == "/c/en/coffee";
    const bool backward = e.start == "/c/en/coffee" && e.end == "/c/en/cup";
    EXPECT_TRUE(forward || backward) << e.uri;
  }
  EXPECT_TRUE(store_.query(EdgeQuery::wildcard("cup", "/c/en/ocean")).empty());
}

TEST_F(HouseholdStore, RelFromConcept) {
  const auto edges = store_.query(EdgeQuery::relFrom("AtLocation", "cup"));
  EXPECT_EQ(edges.size(), 15u);
  EXPECT_EQ(edges[0].end, "/c/en/table");  // weight 4.0, the highest (thesis Listing 8.1)
  EXPECT_EQ(edges[0].weight, 4.0);
  EXPECT_TRUE(has(ends(edges), "/c/en/kitchen"));
  EXPECT_TRUE(has(ends(edges), "/c/en/shelf"));
}

TEST_F(HouseholdStore, RelToConcept) {
  const auto edges = store_.query(EdgeQuery::relTo("AtLocation", "cup"));
  ASSERT_EQ(edges.size(), 1u);
  EXPECT_EQ(edges[0].start, "/c/en/coffee");  // thesis Listing 8.1: cs_AtLocation(coffee,cup,2)
  EXPECT_EQ(edges[0].weight, 2.0);
}

TEST_F(HouseholdStore, RelBetweenConcepts) {
  const auto edges = store_.query(EdgeQuery::relBetween("AtLocation", "cup", "kitchen"));
  ASSERT_EQ(edges.size(), 1u);
  EXPECT_EQ(edges[0].surfaceText, "You are likely to find [[a cup]] in [[the kitchen]]");
  EXPECT_TRUE(store_.query(EdgeQuery::relBetween("AtLocation", "kitchen", "cup")).empty());
  EXPECT_TRUE(store_.contains("AtLocation", "cup", "table"));
  EXPECT_FALSE(store_.contains("UsedFor", "cup", "table"));
}

TEST_F(HouseholdStore, RelAnyIsTheUnionOfBothDirections) {
  const auto all = EdgeQuery::kNoLimit;
  const auto any = store_.query(EdgeQuery::relAny("AtLocation", "cup").withLimit(all));
  EXPECT_EQ(any.size(),
            store_.query(EdgeQuery::relFrom("AtLocation", "cup").withLimit(all)).size() +
                store_.query(EdgeQuery::relTo("AtLocation", "cup").withLimit(all)).size());
}

TEST_F(HouseholdStore, SensesAndPaging) {
  // /c/en/glass matches every sense; /c/en/glass/n/wn/artifact only that one.
  const auto all = store_.query(EdgeQuery::relFrom("IsA", "glass").withLimit(EdgeQuery::kNoLimit));
  EdgeQuery sense = EdgeQuery::relFrom("IsA", "/c/en/glass/n/wn/artifact");
  sense.limit = EdgeQuery::kNoLimit;
  const auto some = store_.query(sense);
  EXPECT_LT(some.size(), all.size());
  ASSERT_FALSE(some.empty());
  for (const auto& e : some) {
    EXPECT_TRUE(e.start.starts_with("/c/en/glass/n/wn/artifact")) << e.start;
  }
  EdgeQuery page = EdgeQuery::connected("glass");
  page.limit = 10;
  page.offset = 5;
  const auto paged = store_.query(page);
  const auto full = store_.query(EdgeQuery::connected("glass").withLimit(EdgeQuery::kNoLimit));
  ASSERT_EQ(paged.size(), 10u);
  EXPECT_EQ(paged[0], full[5]);
  // SOURCES.md counts 461 edge ends on glass; two edges link two senses of glass itself.
  EXPECT_EQ(full.size(), 459u);
}

TEST_F(HouseholdStore, NormalisedMatching) {
  EdgeQuery forks = EdgeQuery::relFrom("AtLocation", "forks").withLimit(EdgeQuery::kNoLimit);
  EXPECT_TRUE(store_.query(forks).empty());
  forks.normalised = true;
  EXPECT_EQ(store_.query(forks).size(),
            store_.query(EdgeQuery::relFrom("AtLocation", "fork").withLimit(0)).size());
}

TEST_F(HouseholdStore, QueriesReturnOnePageOfTwentyByDefaultAsConceptNetsApi) {
  // glass has 459 edges; the default query gives the 20 heaviest, offset pages through the rest.
  const auto full = store_.query(EdgeQuery::connected("glass").withLimit(EdgeQuery::kNoLimit));
  ASSERT_EQ(full.size(), 459u);
  const auto first = store_.query(EdgeQuery::connected("glass"));
  ASSERT_EQ(first.size(), EdgeQuery::kDefaultLimit);
  EdgeQuery next = EdgeQuery::connected("glass");
  next.offset = 20;
  const auto second = store_.query(next);
  ASSERT_EQ(second.size(), 20u);
  for (std::size_t i = 0; i < 20; ++i) {
    EXPECT_EQ(first[i], full[i]);
    EXPECT_EQ(second[i], full[20 + i]);
  }
  next.offset = 450;
  EXPECT_EQ(store_.query(next).size(), 9u);
  // Rel(c,_) pages in the same order as the whole answer, for every relation of glass.
  for (const auto* rel : {"IsA", "HasProperty", "AtLocation", "Synonym"}) {
    const auto all = store_.query(EdgeQuery::relFrom(rel, "glass").withLimit(0));
    const auto page = store_.query(EdgeQuery::relFrom(rel, "glass").withLimit(3));
    ASSERT_EQ(page.size(), std::min<std::size_t>(3, all.size())) << rel;
    for (std::size_t i = 0; i < page.size(); ++i) {
      EXPECT_EQ(page[i], all[i]) << rel;
    }
  }
}

TEST_F(HouseholdStore, OneSidedQueriesAgreeWithTheGeneralQuery) {
  // Rel(c,_) and Rel(_,c) have statements of their own; Rel(c) takes the general one. Their
  // answers agree edge for edge and in order, over senses, paging and normalised matching.
  for (const bool normalised : {false, true}) {
    for (const auto* rel : {"IsA", "AtLocation", "HasProperty", "Synonym", "UsedFor"}) {
      for (const auto* c : {"glass", "cup", "forks", "/c/en/glass/n"}) {
        EdgeQuery any = EdgeQuery::relAny(rel, c).withLimit(0);
        any.normalised = normalised;
        EdgeQuery from = EdgeQuery::relFrom(rel, c).withLimit(0);
        from.normalised = normalised;
        EdgeQuery to = EdgeQuery::relTo(rel, c).withLimit(0);
        to.normalised = normalised;
        const auto all = store_.query(any);
        const auto starts = store_.query(from);
        const auto endsOf = store_.query(to);
        std::vector<Edge> expectFrom, expectTo;
        for (const auto& e : all) {
          for (const auto& mine : starts) {
            if (mine == e) {
              expectFrom.push_back(e);
              break;
            }
          }
          for (const auto& mine : endsOf) {
            if (mine == e) {
              expectTo.push_back(e);
              break;
            }
          }
        }
        EXPECT_EQ(starts, expectFrom) << rel << " " << c;
        EXPECT_EQ(endsOf, expectTo) << rel << " " << c;
        EXPECT_GE(starts.size() + endsOf.size(), all.size()) << rel << " " << c;
        // Pages of the one-sided query are slices of its whole answer.
        for (const std::size_t offset : {0u, 1u, 3u, 7u}) {
          EdgeQuery page = from.withLimit(4);
          page.offset = offset;
          const auto got = store_.query(page);
          const std::size_t expected =
              offset >= starts.size() ? 0 : std::min<std::size_t>(4, starts.size() - offset);
          ASSERT_EQ(got.size(), expected) << rel << " " << c << " " << offset;
          for (std::size_t i = 0; i < got.size(); ++i) {
            EXPECT_EQ(got[i], starts[offset + i]) << rel << " " << c << " " << offset;
          }
        }
      }
    }
  }
  EXPECT_TRUE(store_.query(EdgeQuery::relFrom("NoSuchRelation", "cup")).empty());
  EXPECT_TRUE(store_.query(EdgeQuery::relFrom("IsA", "no_such_concept")).empty());
}

TEST_F(HouseholdStore, QueriesInAReadSessionAnswerAlike) {
  const auto alone = store_.query(EdgeQuery::relFrom("AtLocation", "cup").withLimit(0));
  const auto general = store_.query(EdgeQuery::connected("glass"));
  {
    const auto session = store_.readSession();
    const auto inner = store_.readSession();  // sessions nest
    EXPECT_EQ(store_.query(EdgeQuery::relFrom("AtLocation", "cup").withLimit(0)), alone);
    EXPECT_EQ(store_.query(EdgeQuery::connected("glass")), general);
  }
  EXPECT_EQ(store_.query(EdgeQuery::relFrom("AtLocation", "cup").withLimit(0)), alone);

  ScratchDir dir("session");
  ConceptStore store(dir / "cn.db");
  {
    const auto session = store.readSession();
    EXPECT_TRUE(store.query(EdgeQuery::relFrom("AtLocation", "cup")).empty());
    EXPECT_THROW(store.writer(), StateError);
  }
  EXPECT_EQ(importDump(store, sharedData("household.csv")).added, 2853u);
  auto writer = store.writer();
  const auto session = store.readSession();  // reads the writer's transaction
  EXPECT_EQ(store.query(EdgeQuery::relFrom("AtLocation", "cup").withLimit(0)), alone);
}

TEST_F(HouseholdStore, ReadOnlyAndForeignFiles) {
  EXPECT_THROW(store_.writer(), StateError);
  ScratchDir dir("foreign");
  test::writeFile(dir / "text.db", "this is not a database at all, just some text............");
  EXPECT_THROW(ConceptStore(dir / "text.db"), InputError);
  EXPECT_THROW(ConceptStore(dir / "missing.db", ConceptStore::Mode::ReadOnly), InputError);
  EdgeQuery otherOnly;
  otherOnly.other = "cup";
  EXPECT_THROW(store_.query(otherOnly), InputError);
}

}  // namespace
}  // namespace knowteam::commonsense
