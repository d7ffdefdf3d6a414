#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <thread>

#include "TestData.hpp"
#include "knowteam/commonsense/DumpImporter.hpp"
#include "knowteam/commonsense/RestServer.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::commonsense {
namespace {

// A real server on a loopback port the kernel picks, queried over HTTP as ConceptNet clients do.
class RestServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    {
      ConceptStore store(dir_ / "cn.db");
      importDump(store, test::sharedData("household.csv"));
      importDump(store, test::sharedData("format-sample-assertions.csv"));
    }
    server_ = std::make_unique<RestServer>(dir_ / "cn.db");
    port_ = server_->bind("127.0.0.1", 0);
    thread_ = std::thread([this] { server_->run(); });
  }
  void TearDown() override {
    // A request has been answered before this, so the server is running and stop() ends it.
    // Nothing runs when SetUp failed (the shared data missing, say): the failure is reported then.
    if (server_)
      server_->stop();
    if (thread_.joinable())
      thread_.join();
  }

  nlohmann::json get(const std::string& path, int expectedStatus = 200) {
    httplib::Client client("127.0.0.1", port_);
    client.set_connection_timeout(5);
    client.set_read_timeout(5);
    const auto response = client.Get(path.c_str());
    EXPECT_TRUE(response) << "no answer for " << path;
    if (!response) {
      return {};
    }
    EXPECT_EQ(response->status, expectedStatus) << path << ": " << response->body;
    EXPECT_EQ(response->get_header_value("Content-Type"), "application/json");
    return nlohmann::json::parse(response->body);
  }

  test::ScratchDir dir_{"rest"};
  std::unique_ptr<RestServer> server_;
  int port_ = 0;
  std::thread thread_;
};

TEST_F(RestServerTest, QueryAnswersInConceptNetsShape) {
  const auto j = get("/query?start=/c/en/cup&rel=/r/AtLocation&limit=3");
  EXPECT_EQ(j["@id"], "/query?start=/c/en/cup&rel=/r/AtLocation");
  EXPECT_EQ(j["@context"][0], "http://api.conceptnet.io/ld/conceptnet5.7/context.ld.json");
  ASSERT_EQ(j["edges"].size(), 3u);
  const auto& e = j["edges"][0];
  EXPECT_EQ(e["@id"], "/a/[/r/AtLocation/,/c/en/cup/,/c/en/table/]");
  EXPECT_EQ(e["@type"], "Edge");
  EXPECT_EQ(
      e["rel"],
      (nlohmann::json{{"@id", "/r/AtLocation"}, {"@type", "Relation"}, {"label", "AtLocation"}}));
  EXPECT_EQ(e["start"]["@id"], "/c/en/cup");
  EXPECT_EQ(e["start"]["@type"], "Node");
  EXPECT_EQ(e["start"]["language"], "en");
  EXPECT_EQ(e["start"]["term"], "/c/en/cup");
  EXPECT_EQ(e["end"]["label"], "table");
  EXPECT_EQ(e["weight"], 4.0);
  EXPECT_EQ(e["surfaceText"], "*Something you find on [[a table]] is [[cup]]");
  EXPECT_TRUE(e["sources"].is_array());
  // Paging as ConceptNet does it: a view with firstPage and nextPage.
  EXPECT_EQ(j["view"]["@type"], "PartialCollectionView");
  EXPECT_EQ(j["view"]["paginatedProperty"], "edges");
  EXPECT_EQ(j["view"]["nextPage"], "/query?start=/c/en/cup&rel=/r/AtLocation&offset=3&limit=3");
  const auto last = get("/query?start=/c/en/cup&rel=/r/AtLocation&limit=3&offset=12");
  EXPECT_EQ(last["edges"].size(), 3u);
  EXPECT_FALSE(last["view"].contains("nextPage"));
  EXPECT_EQ(last["view"]["previousPage"],
            "/query?start=/c/en/cup&rel=/r/AtLocation&offset=9&limit=3");
}

TEST_F(RestServerTest, NodeOtherAndSenses) {
  const auto both = get("/query?node=/c/en/cup&other=/c/en/coffee&limit=100");
  ASSERT_FALSE(both["edges"].empty());
  EXPECT_FALSE(both.contains("view"));
  const auto fixture = get("/query?start=/c/en/test/n/wikt/en_1&rel=/r/Antonym&limit=1");
  ASSERT_EQ(fixture["edges"].size(), 1u);
  const auto& e = fixture["edges"][0];
  EXPECT_EQ(e["start"]["sense_label"], "n, en_1");
  EXPECT_EQ(e["dataset"], "/d/wiktionary/en");
  EXPECT_EQ(e["license"], "cc:by-sa/4.0");
  EXPECT_EQ(e["sources"][0]["@type"], "Source");
  EXPECT_EQ(e["sources"][0]["contributor"], "/s/resource/wiktionary/en");
  const auto node = get("/c/en/cup?limit=5");
  EXPECT_EQ(node["@id"], "/c/en/cup");
  EXPECT_EQ(node["edges"].size(), 5u);
  EXPECT_EQ(get("/query?start=/c/en/ocean")["edges"].size(), 0u);
}

TEST_F(RestServerTest, BadRequestsGetConceptNetErrors) {
  const auto limit = get("/query?start=/c/en/cup&limit=lots", 400);
  EXPECT_EQ(limit["error"]["status"], 400);
  EXPECT_NE(limit["error"]["details"].get<std::string>().find("'limit'"), std::string::npos);
  EXPECT_EQ(get("/query?colour=blue", 400)["error"]["status"], 400);
  EXPECT_EQ(get("/query?other=/c/en/cup", 400)["error"]["status"], 400);
  EXPECT_EQ(get("/nothing/here", 404)["error"]["status"], 404);
  // Limits are capped at ConceptNet's 1000.
  EXPECT_LE(get("/query?node=/c/en/glass&limit=5000")["edges"].size(), 1000u);
}

TEST(RestServer, RefusesAFileThatIsNotAStore) {
  test::ScratchDir dir("rest-bad");
  EXPECT_THROW(RestServer(dir / "missing.db"), InputError);
}

}  // namespace
}  // namespace knowteam::commonsense
