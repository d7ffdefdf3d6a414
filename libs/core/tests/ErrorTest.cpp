#include <gtest/gtest.h>

#include "knowteam/core/Error.hpp"

using namespace knowteam;

TEST(Error, SaysWhatAndWhere) {
  const InputError e("unknown task", Location{"plans/Serve.pml", 12, 5, "1402488870347"});
  EXPECT_STREQ(e.what(), "plans/Serve.pml:12:5 [1402488870347]: unknown task");
  EXPECT_EQ(e.message(), "unknown task");
  EXPECT_EQ(e.where().line, 12u);
}

TEST(Error, LeavesOutWhatIsUnknown) {
  EXPECT_STREQ(Error("plain").what(), "plain");
  EXPECT_STREQ(Error("m", Location{"f.lp", 0, 0, ""}).what(), "f.lp: m");
  EXPECT_STREQ(Error("m", Location{"", 3, 0, ""}).what(), "line 3: m");
  EXPECT_STREQ(Error("m", Location{"", 0, 0, "query1"}).what(), "[query1]: m");
}
