#pragma once

// One store for a test program: household.csv (ConceptNet 5 edges with weights), CN-100K
// (train, valid, test) and WordNet 3.0 from Debian's wordnet-base, built once per test binary.
#include <gtest/gtest.h>

#include <memory>

#include "TestData.hpp"
#include "knowteam/commonsense/ConceptStore.hpp"
#include "knowteam/commonsense/DumpImporter.hpp"
#include "knowteam/commonsense/WordNetImporter.hpp"

namespace knowteam::commonsense::test {

inline const std::filesystem::path kWordNet = "/usr/share/wordnet";

class CommonsenseStore : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ASSERT_TRUE(std::filesystem::exists(kWordNet / "data.noun"))
        << "WordNet is missing: run scripts/setup.sh (Debian package wordnet-base)";
    file_ = cachedStore("all", [](const std::filesystem::path& file) {
      ConceptStore store(file);
      importDump(store, sharedData("household.csv"));
      for (const auto* part : {"train.txt", "valid.txt", "test.txt"}) {
        importDump(store, cn100k(part));
      }
      importWordNet(store, kWordNet);
    });
  }

  ConceptStore store_{file_, ConceptStore::Mode::ReadOnly};
  static inline std::filesystem::path file_;
};

}  // namespace knowteam::commonsense::test
