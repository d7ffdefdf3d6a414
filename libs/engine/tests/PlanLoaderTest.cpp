#include <gtest/gtest.h>

#include "knowteam/engine/io/PlanLoader.hpp"

namespace knowteam::engine {
namespace {

const std::string kShared = KNOWTEAM_SHARED_DIR;

TEST(PlanLoaderTest, LoadsServiceRobotFiles2020) {
  const auto result = io::PlanLoader().load({kShared + "/alica-compat/service-robot-ai"});
  for (const auto& d : result.diagnostics) {
    if (d.isError()) {
      ADD_FAILURE() << d.toString();
    }
  }
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(result.model->plans().size(), 5u);
  EXPECT_NE(result.model->planByName("ServeMaster"), nullptr);
}

TEST(PlanLoaderTest, LoadsRapyutaTestFiles2023) {
  const auto result = io::PlanLoader().load({kShared + "/alica-compat/rapyuta-alica-tests"});
  for (const auto& d : result.diagnostics) {
    if (d.isError()) {
      ADD_FAILURE() << d.toString();
    }
  }
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(result.model->plans().size(), 75u);
  EXPECT_EQ(result.model->planTypes().size(), 3u);
  EXPECT_EQ(result.model->behaviours().size(), 26u);
  EXPECT_EQ(result.model->placeholders().size(), 2u);
}

}  // namespace
}  // namespace knowteam::engine
