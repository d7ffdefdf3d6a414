#include "knowteam/commonsense/WordNetImporter.hpp"

#include <array>
#include <chrono>
#include <ctime>
#include <map>
#include <sstream>

#include "LineReader.hpp"
#include "knowteam/commonsense/ConceptUri.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::commonsense {

namespace {

constexpr const char* kDataset = "/d/knowteam/wordnet/3.0";
constexpr const char* kLicense = "wordnet";
constexpr const char* kSources =
    R"([{"contributor": "/s/resource/wordnet/3.0", "process": "/s/process/knowteam/import-wordnet"}])";
constexpr double kWeight = 2.0;

// WordNet 3.0's lexicographer files, by number (lexnames(5WN)); the part after the dot names the
// sense in ConceptNet's URIs.
constexpr std::array<const char*, 45> kLexNames = {
    "all",           "pert",       "all",           "tops",        "act",
    "animal",        "artifact",   "attribute",     "body",        "cognition",
    "communication", "event",      "feeling",       "food",        "group",
    "location",      "motive",     "object",        "person",      "phenomenon",
    "plant",         "possession", "process",       "quantity",    "relation",
    "shape",         "state",      "substance",     "time",        "body",
    "change",        "cognition",  "communication", "competition", "consumption",
    "contact",       "creation",   "emotion",       "motion",      "perception",
    "possession",    "social",     "stative",       "weather",     "ppl"};

struct Pointer {
  std::string symbol;
  std::string offset;
  char pos = 'n';
  unsigned source = 0;  // word number in this synset, 0: the whole synset
  unsigned target = 0;
};

struct Synset {
  std::vector<std::string> uris;  // one concept URI per word
  std::vector<Pointer> pointers;
};

char conceptPos(char ssType) {
  return ssType == 's' ? 'a' : ssType;
}

std::string lemmaUri(std::string word, char pos, unsigned lexFile) {
  if (const auto paren = word.find('('); paren != std::string::npos) {
    word.erase(paren);  // adjective markers: "galore(ip)"
  }
  for (auto& c : word) {
    c = (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  }
  return "/c/en/" + word + "/" + std::string(1, pos) + "/wn/" + kLexNames.at(lexFile);
}

// Parses one data line; throws std::invalid_argument with the reason.
std::pair<std::string, Synset> parseLine(std::string_view line) {
  std::istringstream in{std::string(line.substr(0, line.find(" | ")))};
  std::string offset, ssType, wordCountHex;
  unsigned lexFile = 0;
  if (!(in >> offset >> lexFile >> ssType >> wordCountHex) || ssType.size() != 1 ||
      lexFile >= kLexNames.size()) {
    throw std::invalid_argument("not a WordNet synset line (offset lex_filenum ss_type w_cnt ...)");
  }
  Synset synset;
  const char pos = conceptPos(ssType[0]);
  const auto words = std::stoul(wordCountHex, nullptr, 16);
  for (unsigned long i = 0; i < words; ++i) {
    std::string word, lexId;
    if (!(in >> word >> lexId)) {
      throw std::invalid_argument("synset " + offset + " has fewer words than its count says");
    }
    synset.uris.push_back(lemmaUri(word, pos, lexFile));
  }
  unsigned pointers = 0;
  if (!(in >> pointers)) {
    throw std::invalid_argument("synset " + offset + " has no pointer count");
  }
  for (unsigned i = 0; i < pointers; ++i) {
    Pointer p;
    std::string posText, sourceTarget;
    if (!(in >> p.symbol >> p.offset >> posText >> sourceTarget) || sourceTarget.size() != 4 ||
        posText.size() != 1) {
      throw std::invalid_argument("synset " + offset + ": pointer " + std::to_string(i + 1) +
                                  " is incomplete");
    }
    p.pos = posText[0];
    p.source = static_cast<unsigned>(std::stoul(sourceTarget.substr(0, 2), nullptr, 16));
    p.target = static_cast<unsigned>(std::stoul(sourceTarget.substr(2, 2), nullptr, 16));
    synset.pointers.push_back(std::move(p));
  }
  return {std::string(1, ssType[0] == 's' ? 'a' : ssType[0]) + offset, std::move(synset)};
}

std::string utcNow() {
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

}  // namespace

ImportReport importWordNet(ConceptStore& store, const std::filesystem::path& directory,
                           const ImportOptions& options) {
  ImportReport report;
  report.file = directory.string();
  std::map<std::string, Synset> synsets;  // key: pos letter (a for satellites) + offset
  for (const auto* name : {"data.noun", "data.verb", "data.adj", "data.adv"}) {
    const auto file = directory / name;
    if (!std::filesystem::exists(file)) {
      throw InputError("no WordNet database here (install Debian's wordnet-base)",
                       Location(file.string()));
    }
    LineReader reader(file);
    std::string_view line;
    while (reader.next(line)) {
      ++report.lines;
      if (line.empty() || line.front() == ' ') {
        continue;  // the licence header
      }
      try {
        auto [key, synset] = parseLine(line);
        synsets.emplace(std::move(key), std::move(synset));
      } catch (const std::exception& e) {
        ++report.malformed;
        if (report.problems.size() < options.maxProblems) {
          report.problems.push_back({reader.lineNumber(), std::string(name) + ": " + e.what()});
        }
      }
    }
  }

  std::set<std::string> relations;
  for (const auto& r : options.relations) {
    relations.insert(relationUri(r));
  }
  auto writer = store.writer();
  auto emit = [&](const char* rel, const std::string& start, const std::string& end) {
    if (start == end || (!relations.empty() && !relations.contains(rel)) ||
        kWeight < options.minWeight) {
      ++report.filtered;
      return;
    }
    Edge e;
    e.rel = rel;
    e.start = start;
    e.end = end;
    e.uri = assertionUri(e.rel, e.start, e.end);
    e.weight = kWeight;
    e.dataset = kDataset;
    e.license = kLicense;
    e.sources = kSources;
    if (writer.add(e)) {
      ++report.added;
    } else {
      ++report.duplicates;
    }
  };
  std::uint64_t done = 0;
  for (const auto& [key, synset] : synsets) {
    for (std::size_t i = 0; i < synset.uris.size(); ++i) {
      for (std::size_t j = i + 1; j < synset.uris.size(); ++j) {
        emit("/r/Synonym", synset.uris[i], synset.uris[j]);
      }
    }
    for (const auto& p : synset.pointers) {
      const auto target = synsets.find(std::string(1, p.pos == 's' ? 'a' : p.pos) + p.offset);
      if (target == synsets.end()) {
        continue;
      }
      const auto& to = target->second.uris;
      if (p.symbol == "@" || p.symbol == "@i" || p.symbol == "#p" || p.symbol == "#m") {
        const char* rel = p.symbol[0] == '@' ? "/r/IsA" : "/r/PartOf";
        for (const auto& w : synset.uris) {
          for (const auto& h : to) {
            emit(rel, w, h);
          }
        }
      } else if (p.symbol == "!" && p.source > 0 && p.target > 0 &&
                 p.source <= synset.uris.size() && p.target <= to.size()) {
        const auto& a = synset.uris[p.source - 1];
        const auto& b = to[p.target - 1];
        if (a < b) {  // WordNet lists each antonym pair from both sides
          emit("/r/Antonym", a, b);
        }
      }
    }
    if (options.progress && ++done % 10000 == 0) {
      options.progress({done, report.added, done, synsets.size()});
    }
  }
  const auto copies = writer.settle();
  report.added -= copies;
  report.duplicates += copies;
  ImportRecord record;
  record.source = "wordnet:" + std::filesystem::absolute(directory).string();
  record.format = "wordnet";
  record.finishedAt = utcNow();
  record.lines = report.lines;
  record.added = report.added;
  record.duplicates = report.duplicates;
  record.filtered = report.filtered;
  record.malformed = report.malformed;
  writer.record(record);
  writer.commit();
  if (options.progress) {
    options.progress({synsets.size(), report.added, synsets.size(), synsets.size()});
  }
  return report;
}

}  // namespace knowteam::commonsense
