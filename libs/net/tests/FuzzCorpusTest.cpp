#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <vector>

#include "../fuzz/DecoderFuzzBody.hpp"

namespace knowteam::net {
namespace {

std::vector<std::uint8_t> readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Replays the fuzzer's seed corpus through its body, so the body is exercised by every test run
// and the seeds stay valid envelopes (most of them must decode).
TEST(FuzzCorpus, SeedsDecodeAndNeverCrash) {
  std::size_t files = 0;
  std::size_t decoded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(KNOWTEAM_NET_CORPUS_DIR)) {
    const auto bytes = readFile(entry.path());
    ++files;
    decoded += fuzz::decodeMessage(bytes.data(), bytes.size()) ? 1 : 0;
  }
  EXPECT_GE(files, 10u);
  EXPECT_GE(decoded, 10u);
}

// A cheap stand-in for a fuzzing session in every test run: seeded random mutations of the seeds.
TEST(FuzzCorpus, SeededMutationsNeverCrash) {
  std::vector<std::vector<std::uint8_t>> seeds;
  for (const auto& entry : std::filesystem::directory_iterator(KNOWTEAM_NET_CORPUS_DIR)) {
    seeds.push_back(readFile(entry.path()));
  }
  ASSERT_FALSE(seeds.empty());
  std::mt19937 random(20201207);
  for (int i = 0; i < 20000; ++i) {
    auto bytes = seeds[random() % seeds.size()];
    const int edits = 1 + static_cast<int>(random() % 4);
    for (int e = 0; e < edits && !bytes.empty(); ++e) {
      switch (random() % 3) {
        case 0:
          bytes[random() % bytes.size()] = static_cast<std::uint8_t>(random());
          break;
        case 1:
          bytes.resize(random() % (bytes.size() + 1));
          break;
        default:
          bytes.insert(bytes.begin() + static_cast<long>(random() % bytes.size()),
                       static_cast<std::uint8_t>(random()));
      }
    }
    fuzz::decodeMessage(bytes.data(), bytes.size());
  }
}

}  // namespace
}  // namespace knowteam::net
