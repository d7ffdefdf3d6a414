#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

#include "knowteam/core/Error.hpp"
#include "knowteam/net/TeamKeyStore.hpp"

namespace knowteam::net {
namespace {

namespace fs = std::filesystem;

class TeamKeyStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("knowteam-keys-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(TeamKeyStoreTest, MakeLoadListWithPrivatePermissions) {
  TeamKeyStore store(dir_ / "keys");
  EXPECT_TRUE(store.list().empty());
  const TeamKey made = store.make("turtles");
  EXPECT_EQ(made.keys.publicKey.size(), 40u);
  EXPECT_EQ(made.keys.secretKey.size(), 40u);
  EXPECT_EQ(CurveKeyPair::fromSecret(made.keys.secretKey).publicKey, made.keys.publicKey);
  struct stat st {};
  ASSERT_EQ(::stat(made.file.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  ASSERT_EQ(::stat((dir_ / "keys").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0700u);

  const TeamKey loaded = store.load("turtles");
  EXPECT_EQ(loaded.keys.publicKey, made.keys.publicKey);
  EXPECT_EQ(loaded.keys.secretKey, made.keys.secretKey);
  store.make("alpha");
  const auto all = store.list();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].team, "alpha");
  EXPECT_EQ(all[1].team, "turtles");
}

TEST_F(TeamKeyStoreTest, RefusesToOverwriteUnlessAsked) {
  TeamKeyStore store(dir_);
  const TeamKey first = store.make("t");
  EXPECT_THROW(store.make("t"), StateError);
  EXPECT_EQ(store.load("t").keys.secretKey, first.keys.secretKey);
  const TeamKey second = store.make("t", true);
  EXPECT_NE(second.keys.secretKey, first.keys.secretKey);
}

TEST_F(TeamKeyStoreTest, BadNamesAndFilesAreReportedWithFileAndLine) {
  TeamKeyStore store(dir_);
  EXPECT_THROW(store.make("../etc"), InputError);
  EXPECT_THROW(store.make(""), InputError);
  EXPECT_THROW(store.make(".hidden"), InputError);
  try {
    store.load("missing");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.key"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("knowteam keys make"), std::string::npos);
  }
  const TeamKey good = store.make("t");
  std::ofstream(dir_ / "broken.key")
      << "team = broken\npublic = " << good.keys.publicKey << "\nsecret = tooshort\n";
  try {
    store.load("broken");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.key:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("40"), std::string::npos) << e.what();
  }
  const TeamKey other = store.make("u");
  std::ofstream(dir_ / "mixed.key") << "team = mixed\npublic = " << good.keys.publicKey
                                    << "\nsecret = " << other.keys.secretKey << "\n";
  EXPECT_THROW(store.load("mixed"), InputError);
  std::ofstream(dir_ / "junk.key") << "what\n";
  try {
    store.load("junk");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("junk.key:1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(checkZ85Key(std::string(40, '~'), "k"), InputError);
}

}  // namespace
}  // namespace knowteam::net
