// Rel(c,_) / Rel(_,c) and the other queries through the root indexes (schema version 5), the
// same answers from version 3 and 4 stores (read as they are, upgraded by their first writer),
// refused versions, and a read-only store's kept read transaction while another connection
// imports.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <string>
#include <vector>

#include "TestData.hpp"
#include "knowteam/commonsense/ConceptStore.hpp"
#include "knowteam/commonsense/DumpImporter.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::commonsense {
namespace {

using test::ScratchDir;
using test::writeFile;

std::string line(const std::string& rel, const std::string& start, const std::string& end,
                 double weight) {
  return "/a/[/r/" + rel + "/," + start + "/," + end + "/]\t/r/" + rel + "\t" + start + "\t" + end +
         "\t{\"weight\": " + std::to_string(weight) + "}\n";
}

// "glass" has four senses with edges; ties of weight across senses are ordered by edge id (the
// order of the lines); /c/en/glasses is another term.
std::string senses() {
  return line("UsedFor", "/c/en/glass/n", "/c/en/drink", 2) +
         line("UsedFor", "/c/en/glass", "/c/en/window", 3) +
         line("UsedFor", "/c/en/glass/n/wn/artifact", "/c/en/wine", 2) +
         line("UsedFor", "/c/en/glass", "/c/en/lens", 1) +
         line("UsedFor", "/c/en/glass/a", "/c/en/clear", 5) +
         line("UsedFor", "/c/en/glasses", "/c/en/see", 9) +
         line("IsA", "/c/en/glass", "/c/en/material", 4) +
         line("UsedFor", "/c/en/juice", "/c/en/drink", 2) +
         line("UsedFor", "/c/en/water", "/c/en/drink/v", 1.5);
}

std::vector<std::string> far(const std::vector<Edge>& edges, bool ends) {
  std::vector<std::string> out;
  for (const auto& e : edges) {
    out.push_back(ends ? e.end : e.start);
  }
  return out;
}

EdgeQuery paged(EdgeQuery q, std::size_t limit, std::size_t offset) {
  q.limit = limit;
  q.offset = offset;
  return q;
}

// The queries compared between versions: every side, sense and page.
std::vector<EdgeQuery> queries() {
  std::vector<EdgeQuery> out;
  for (const auto* c : {"glass", "/c/en/glass/n", "/c/en/glass/", "glasses", "drink", "nothing"}) {
    for (const auto& q : {EdgeQuery::relFrom("UsedFor", c), EdgeQuery::relTo("UsedFor", c)}) {
      for (const auto& [limit, offset] : std::vector<std::pair<std::size_t, std::size_t>>{
               {20, 0}, {2, 0}, {2, 1}, {5, 3}, {1, 4}, {3, 5}, {EdgeQuery::kNoLimit, 2}}) {
        out.push_back(paged(q, limit, offset));
        auto normalised = paged(q, limit, offset);
        normalised.normalised = true;
        out.push_back(normalised);
      }
    }
  }
  // The statement built per query: both ends, either end, a prefix that is no concept.
  out.push_back(EdgeQuery::relBetween("UsedFor", "glass", "drink"));
  out.push_back(EdgeQuery::relBetween("UsedFor", "/c/en/glass/n", "drink"));
  out.push_back(EdgeQuery::relBetween("UsedFor", "water", "/c/en/drink/v"));
  out.push_back(EdgeQuery::wildcard("drink", "glass"));
  out.push_back(EdgeQuery::connected("drink"));
  out.push_back(EdgeQuery::connected("/c/en/glass/n"));
  out.push_back(EdgeQuery::relAny("UsedFor", "drink"));
  out.push_back(EdgeQuery::relFrom("UsedFor", "/c/en"));
  EdgeQuery both;
  both.start = "glasses";
  both.end = "see";
  both.normalised = true;
  out.push_back(both);
  return out;
}

std::vector<std::vector<Edge>> answers(ConceptStore& store) {
  std::vector<std::vector<Edge>> out;
  for (const auto& q : queries()) {
    out.push_back(store.query(q));
  }
  return out;
}

void sql(const std::filesystem::path& file, const std::string& text) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  char* error = nullptr;
  const int rc = sqlite3_exec(db, text.c_str(), nullptr, nullptr, &error);
  const std::string message = error ? error : "";
  sqlite3_free(error);
  sqlite3_close(db);
  ASSERT_EQ(rc, SQLITE_OK) << message;
}

std::string version(const std::filesystem::path& file) {
  sqlite3* db = nullptr;
  sqlite3_open(file.c_str(), &db);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db, "SELECT value FROM meta WHERE key = 'version'", -1, &s, nullptr);
  std::string v =
      sqlite3_step(s) == SQLITE_ROW ? reinterpret_cast<const char*>(sqlite3_column_text(s, 0)) : "";
  sqlite3_finalize(s);
  sqlite3_close(db);
  return v;
}

// What a version 4 store of the same edges looks like: per-id indexes beside the root ones.
void toVersion4(const std::filesystem::path& file) {
  sql(file,
      "CREATE INDEX edges_start_rel ON edges(start_id, rel_id, weight DESC); "
      "CREATE INDEX edges_end_rel ON edges(end_id, rel_id, weight DESC); "
      "CREATE INDEX concepts_term ON concepts(term); "
      "UPDATE meta SET value = '4' WHERE key = 'version'");
}

bool hasIndex(const std::filesystem::path& file, const std::string& name) {
  sqlite3* db = nullptr;
  sqlite3_open(file.c_str(), &db);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db, "SELECT 1 FROM sqlite_master WHERE type = 'index' AND name = ?", -1, &s,
                     nullptr);
  sqlite3_bind_text(s, 1, name.c_str(), -1, SQLITE_TRANSIENT);
  const bool found = sqlite3_step(s) == SQLITE_ROW;
  sqlite3_finalize(s);
  sqlite3_close(db);
  return found;
}

// What a version 3 store of the same edges looks like: no root columns or indexes, per-id ones.
void toVersion3(const std::filesystem::path& file) {
  toVersion4(file);
  sql(file,
      "DROP INDEX edges_start_root; DROP INDEX edges_end_root; "
      "ALTER TABLE edges DROP COLUMN start_root; ALTER TABLE edges DROP COLUMN end_root; "
      "UPDATE meta SET value = '3' WHERE key = 'version'");
}

// A store of the current version in dir/cn.db holding senses(), and its answers to queries().
std::vector<std::vector<Edge>> currentStore(const ScratchDir& dir) {
  writeFile(dir / "senses.csv", senses());
  ConceptStore store(dir / "cn.db");
  importDump(store, dir / "senses.csv");
  return answers(store);
}

TEST(RootQueries, EverySenseOfATermInOneOrderWithOffsets) {
  ScratchDir dir("roots");
  writeFile(dir / "senses.csv", senses());
  ConceptStore store(dir / "cn.db");
  importDump(store, dir / "senses.csv");
  const auto from = EdgeQuery::relFrom("UsedFor", "glass");
  EXPECT_EQ(far(store.query(from), true),
            (std::vector<std::string>{"/c/en/clear", "/c/en/window", "/c/en/drink", "/c/en/wine",
                                      "/c/en/lens"}));
  const auto page = store.query(paged(from, 2, 1));
  EXPECT_EQ(far(page, true), (std::vector<std::string>{"/c/en/window", "/c/en/drink"}));
  ASSERT_EQ(page.size(), 2u);
  EXPECT_EQ(page[1].start, "/c/en/glass/n");  // the edge's own sense, not the term asked for
  EXPECT_EQ(page[1].uri, "/a/[/r/UsedFor/,/c/en/glass/n/,/c/en/drink/]");
  EXPECT_EQ(far(store.query(paged(from, 5, 3)), true),
            (std::vector<std::string>{"/c/en/wine", "/c/en/lens"}));
  EXPECT_TRUE(store.query(paged(from, 3, 5)).empty());
  EXPECT_EQ(far(store.query(EdgeQuery::relTo("UsedFor", "drink")), false),
            (std::vector<std::string>{"/c/en/glass/n", "/c/en/juice", "/c/en/water"}));
  // A URI with a sense matches it and the senses below it, as before.
  EXPECT_EQ(far(store.query(EdgeQuery::relFrom("UsedFor", "/c/en/glass/n")), true),
            (std::vector<std::string>{"/c/en/drink", "/c/en/wine"}));
  EXPECT_EQ(far(store.query(EdgeQuery::relFrom("UsedFor", "glasses")), true),
            (std::vector<std::string>{"/c/en/see"}));
  // A sense at the end: its term's root range, keeping that sense's edges.
  EXPECT_EQ(far(store.query(EdgeQuery::relTo("UsedFor", "/c/en/drink/v")), false),
            (std::vector<std::string>{"/c/en/water"}));
  EXPECT_TRUE(store.query(EdgeQuery::relTo("UsedFor", "/c/en/drink/n")).empty());
  // Both ends given, by term and by sense.
  EXPECT_EQ(store.query(EdgeQuery::relBetween("UsedFor", "glass", "drink")).size(), 1u);
  EXPECT_EQ(store.query(EdgeQuery::relBetween("UsedFor", "/c/en/glass/a", "drink")).size(), 0u);
  EXPECT_EQ(far(store.query(EdgeQuery::wildcard("drink", "water")), false),
            (std::vector<std::string>{"/c/en/water"}));
}

TEST(StoreUpgrade, AVersion3StoreAnswersAlikeAndItsFirstWriterUpgradesIt) {
  ScratchDir dir("upgrade");
  const auto current = currentStore(dir);
  toVersion3(dir / "cn.db");
  {
    ConceptStore old(dir / "cn.db", ConceptStore::Mode::ReadOnly);
    EXPECT_EQ(answers(old), current);  // read through the per-sense statements
  }
  EXPECT_EQ(version(dir / "cn.db"), "3");
  ConceptStore store(dir / "cn.db");
  EXPECT_EQ(answers(store), current);
  // A new sense of a known term, and a new edge between known concepts, by a writer into a
  // filled store: their roots come from the store.
  writeFile(dir / "more.csv", line("UsedFor", "/c/en/glass/n/wn/substance", "/c/en/vase", 6) +
                                  line("UsedFor", "/c/en/glass/n", "/c/en/window", 0.5));
  const auto report = importDump(store, dir / "more.csv");
  EXPECT_EQ(report.added, 2u);
  EXPECT_EQ(version(dir / "cn.db"), "5");
  EXPECT_TRUE(hasIndex(dir / "cn.db", "edges_start_root"));
  EXPECT_FALSE(hasIndex(dir / "cn.db", "edges_start_rel"));
  EXPECT_EQ(far(store.query(EdgeQuery::relFrom("UsedFor", "glass")), true),
            (std::vector<std::string>{"/c/en/vase", "/c/en/clear", "/c/en/window", "/c/en/drink",
                                      "/c/en/wine", "/c/en/lens", "/c/en/window"}));
  EXPECT_EQ(importDump(store, dir / "more.csv").duplicates, 2u);
}

TEST(StoreUpgrade, AVersion4StoreAnswersAlikeAndItsFirstWriterDropsThePerIdIndexes) {
  ScratchDir dir("upgrade4");
  const auto current = currentStore(dir);
  EXPECT_EQ(version(dir / "cn.db"), "5");
  EXPECT_FALSE(hasIndex(dir / "cn.db", "edges_end_rel"));
  toVersion4(dir / "cn.db");
  {
    ConceptStore old(dir / "cn.db", ConceptStore::Mode::ReadOnly);
    EXPECT_EQ(answers(old), current);
  }
  ConceptStore store(dir / "cn.db");
  writeFile(dir / "more.csv", line("UsedFor", "/c/en/glass/n", "/c/en/window", 0.5));
  EXPECT_EQ(importDump(store, dir / "more.csv").added, 1u);
  EXPECT_EQ(version(dir / "cn.db"), "5");
  EXPECT_FALSE(hasIndex(dir / "cn.db", "edges_start_rel"));
  EXPECT_FALSE(hasIndex(dir / "cn.db", "edges_end_rel"));
  EXPECT_FALSE(hasIndex(dir / "cn.db", "concepts_term"));
  EXPECT_TRUE(hasIndex(dir / "cn.db", "concepts_uri"));
  EXPECT_EQ(store.query(EdgeQuery::relTo("UsedFor", "window")).size(), 2u);
  // A new sense of a known term, by a writer into a filled store, gets the term's root.
  writeFile(dir / "sense.csv", line("UsedFor", "/c/en/glass/v", "/c/en/glaze", 8));
  EXPECT_EQ(importDump(store, dir / "sense.csv").added, 1u);
  EXPECT_EQ(far(store.query(paged(EdgeQuery::relFrom("UsedFor", "glass"), 2, 0)), true),
            (std::vector<std::string>{"/c/en/glaze", "/c/en/clear"}));
}

TEST(StoreUpgrade, OtherVersionsAreRefusedWithWhatToDo) {
  ScratchDir dir("versions");
  writeFile(dir / "senses.csv", senses());
  {
    ConceptStore store(dir / "cn.db");
    importDump(store, dir / "senses.csv");
  }
  for (const auto* v : {"1", "6"}) {
    sql(dir / "cn.db", std::string("UPDATE meta SET value = '") + v + "' WHERE key = 'version'");
    try {
      ConceptStore store(dir / "cn.db", ConceptStore::Mode::ReadOnly);
      FAIL() << "version " << v << " was opened";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("schema version " + std::string(v) + " is not a supported version"),
                std::string::npos)
          << what;
      EXPECT_NE(what.find("import the dumps again into a new store"), std::string::npos) << what;
      EXPECT_NE(what.find("cn.db"), std::string::npos) << what;
    }
  }
}

TEST(LingeringRead, AnImportByAnotherConnectionIsSeenByTheNextQuery) {
  ScratchDir dir("linger");
  writeFile(dir / "senses.csv", senses());
  {
    ConceptStore store(dir / "cn.db");
    importDump(store, dir / "senses.csv");
  }
  ConceptStore reader(dir / "cn.db", ConceptStore::Mode::ReadOnly);
  const auto from = EdgeQuery::relFrom("UsedFor", "glass");
  ASSERT_EQ(reader.query(from).size(), 5u);  // its read transaction stays open after this
  {
    // The writer's commit waits (busy timeout) until the reader's thread ends that transaction.
    ConceptStore writer(dir / "cn.db");
    writeFile(dir / "more.csv", line("UsedFor", "/c/en/glass/v", "/c/en/glaze", 7));
    EXPECT_EQ(importDump(writer, dir / "more.csv").added, 1u);
  }
  const auto after = reader.query(from);
  ASSERT_EQ(after.size(), 6u);
  EXPECT_EQ(after[0].start, "/c/en/glass/v");
  EXPECT_EQ(reader.query(EdgeQuery::relTo("UsedFor", "glaze")).size(), 1u);
  EXPECT_EQ(reader.stats().edges, 10u);
  // Sessions and queries alone take turns on the one connection.
  {
    const auto session = reader.readSession();
    EXPECT_EQ(reader.query(from).size(), 6u);
  }
  EXPECT_EQ(reader.query(from).size(), 6u);
}

}  // namespace
}  // namespace knowteam::commonsense
