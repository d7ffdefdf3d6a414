#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>

#include "CommonsenseFixture.hpp"
#include "knowteam/commonsense/AssistanceSearch.hpp"
#include "knowteam/commonsense/ConceptNormaliser.hpp"
#include "knowteam/commonsense/ConceptUri.hpp"
#include "knowteam/commonsense/TypicalLocationSearch.hpp"

namespace knowteam::commonsense {
namespace {

std::vector<std::string> names(const std::vector<Finding>& findings) {
  std::vector<std::string> out;
  for (const auto& f : findings) {
    out.push_back(displayText(f.uri));
  }
  return out;
}

bool has(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

using SearchOnRealData = test::CommonsenseStore;

TEST_F(SearchOnRealData, Algorithm2FindsRoomsForCups) {
  TypicalLocationSearch search(store_);
  const auto rooms = search.run("cup", "room");
  const auto found = names(rooms);
  for (const auto& r : rooms) {
    std::cout << "  " << displayText(r.uri) << ": " << r.paths.front().toString() << "\n";
  }
  // cup -AtLocation-> kitchen (household.csv, weight 2) and kitchen IsA room (WordNet).
  ASSERT_TRUE(has(found, "kitchen"));
  const auto kitchen = std::find_if(rooms.begin(), rooms.end(),
                                    [](const Finding& f) { return f.uri == "/c/en/kitchen"; });
  EXPECT_EQ(kitchen->paths.front().concepts.front(), "/c/en/cup");
  EXPECT_LE(kitchen->paths.front().count("/r/AtLocation"), 2u);
  for (const auto& r : rooms) {
    for (const auto& p : r.paths) {
      EXPECT_GE(p.count("/r/AtLocation"), 1u);
      EXPECT_LE(p.count("/r/AtLocation"), 2u) << p.toString();
      EXPECT_EQ(p.last(), r.uri);
    }
  }
}

TEST_F(SearchOnRealData, Algorithm2DepthAndExactMatching) {
  TypicalLocationSearch search(store_);
  const auto one = search.run("cup", "room", 1);
  const auto two = search.run("cup", "room", 2);
  EXPECT_LE(one.size(), two.size());
  for (const auto& r : one) {
    for (const auto& p : r.paths) {
      EXPECT_EQ(p.count("/r/AtLocation"), 1u);
    }
  }
  EXPECT_TRUE(search.run("cup", "/c/en/no_such_type").empty());
  EXPECT_TRUE(search.run("/c/en/no_such_object", "room").empty());
}

// Thesis Table 12.3: conditions, activities, assisting actions or objects.
struct TableRow {
  std::string condition;
  std::vector<std::string> activities;
  std::vector<std::string> assists;
};

const std::vector<TableRow> kTable123 = {
    {"tired",
     {"rest", "sleep"},
     {"sitting down", "sleeping at night", "going to sleep", "bed", "hotel"}},
    {"thirsty", {"drink", "drink water"}, {"water", "ice", "beer mug", "faucet", "glass"}},
    {"hungry",
     {"cook", "eat food", "cook meal"},
     {"fork", "forks", "indian restaurant", "stove", "kitchen"}},
    {"hot", {"cool off", "swim"}, {"fan", "pool", "river", "stream", "ocean"}},
    {"cold", {"light fire", "start fire"}, {"match", "matches", "flint", "kindling", "lighter"}},
    {"bored",
     {"watch television", "play games"},
     {"living room", "playroom", "computer", "family room", "basketball court"}},
    {"ill", {"go to doctor", "lie down"}, {"illness", "bed"}},
    {"smell",
     {"take shower", "take bath"},
     {"shower head", "shower stall", "portable shower head", "bathtub", "tub"}},
    {"stink", {"bathe"}, {"bars of soap", "bathtub", "wash cloth", "separate shower"}},
    {"lonely", {"call friend"}, {"telephone"}},
};

// The normal form of a table entry, as the search reports concepts ("forks" is "fork").
std::string normal(const std::string& text) {
  return displayText(ConceptNormaliser().normaliseUri(conceptUri(text)));
}

TEST_F(SearchOnRealData, Algorithm3ReproducesPartsOfTable123) {
  AssistanceSearch search(store_);
  std::size_t activities = 0, activitiesFound = 0, assists = 0, assistsFound = 0;
  std::map<std::string, std::vector<std::string>> reproduced;
  for (const auto& row : kTable123) {
    const auto result = search.run(row.condition);
    const auto a = names(result.activities);
    const auto o = names(result.assists);
    std::cout << row.condition << ":\n  activities:";
    for (const auto& x : row.activities) {
      const bool ok = has(a, normal(x));
      std::cout << " " << x << (ok ? " [yes]" : " [no]");
      activities += 1;
      activitiesFound += ok ? 1 : 0;
      if (ok) {
        reproduced[row.condition].push_back(x);
      }
    }
    std::cout << "\n  assists:";
    for (const auto& x : row.assists) {
      const bool ok = has(o, normal(x));
      std::cout << " " << x << (ok ? " [yes]" : " [no]");
      assists += 1;
      assistsFound += ok ? 1 : 0;
      if (ok) {
        reproduced[row.condition].push_back(x);
      }
    }
    std::cout << "\n  (" << result.activities.size() << " activities, " << result.assists.size()
              << " assists found)\n";
    for (const auto& f : result.assists) {
      ASSERT_FALSE(f.paths.empty());
      const auto& p = f.paths.front();
      EXPECT_EQ(p.concepts.front(), ConceptNormaliser().normaliseUri(conceptUri(row.condition)));
      EXPECT_GE(p.count("/r/UsedFor"), 1u) << p.toString();
    }
  }
  std::cout << "Table 12.3 reproduced: " << activitiesFound << "/" << activities << " activities, "
            << assistsFound << "/" << assists << " assists\n";
  RecordProperty("activities_reproduced", static_cast<int>(activitiesFound));
  RecordProperty("assists_reproduced", static_cast<int>(assistsFound));
  // What household.csv + CN-100K + WordNet reproduce; the rest needs the full ConceptNet dump
  // (CN-100K has no MotivatedByGoal/CausesDesire edge for "tired", "bored", "smell" or "stink").
  const std::map<std::string, std::vector<std::string>> expected = {
      {"cold", {"light fire", "start fire", "match", "matches", "lighter"}},
      {"hot", {"cool off", "swim", "fan", "pool", "river", "stream", "ocean"}},
      {"hungry",
       {"cook", "eat food", "cook meal", "fork", "forks", "indian restaurant", "stove", "kitchen"}},
      {"ill", {"go to doctor", "lie down", "bed"}},
      {"lonely", {"call friend", "telephone"}},
      {"thirsty", {"drink", "drink water", "water", "ice", "beer mug", "glass"}},
  };
  EXPECT_EQ(reproduced, expected);
  EXPECT_EQ(activitiesFound, 12u);
  EXPECT_EQ(assistsFound, 19u);
}

}  // namespace
}  // namespace knowteam::commonsense

namespace knowteam::commonsense {
namespace {

using WordNetInStore = test::CommonsenseStore;

TEST_F(WordNetInStore, EdgesHaveConceptNetShapes) {
  const auto kitchen = store_.query(EdgeQuery::relBetween("IsA", "kitchen", "room"));
  ASSERT_FALSE(kitchen.empty());
  const auto wn = std::find_if(kitchen.begin(), kitchen.end(), [](const Edge& e) {
    return e.dataset == "/d/knowteam/wordnet/3.0";
  });
  ASSERT_NE(wn, kitchen.end());
  EXPECT_EQ(wn->uri, "/a/[/r/IsA/,/c/en/kitchen/n/wn/artifact/,/c/en/room/n/wn/artifact/]");
  EXPECT_EQ(wn->weight, 2.0);
  EXPECT_EQ(wn->license, "wordnet");
  EXPECT_FALSE(store_.query(EdgeQuery::relBetween("Antonym", "clean", "dirty")).empty());
  EXPECT_FALSE(store_.query(EdgeQuery::relBetween("PartOf", "kitchen", "dwelling")).empty());
  EXPECT_FALSE(store_.query(EdgeQuery::wildcard("cup", "/c/en/loving_cup")).empty());
  std::uint64_t wordnet = 0;
  for (const auto& [name, count] : store_.stats().datasets) {
    wordnet += name == "/d/knowteam/wordnet/3.0" ? count : 0;
  }
  // Debian's WordNet 3.0: 615,069 distinct edges (Synonym, IsA, PartOf, Antonym).
  EXPECT_EQ(wordnet, 615069u);
}

}  // namespace
}  // namespace knowteam::commonsense
