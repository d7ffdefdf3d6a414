#include "knowteam/commonsense/DumpImporter.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <optional>

#include "LineReader.hpp"
#include "knowteam/commonsense/ConceptUri.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::commonsense {

namespace {

// Splits on tabs into at most N fields; returns the number of fields found (N+1 means "more").
template <std::size_t N>
std::size_t splitTabs(std::string_view line, std::array<std::string_view, N>& fields) {
  std::size_t count = 0;
  std::size_t begin = 0;
  while (true) {
    const auto tab = line.find('\t', begin);
    const auto stop = tab == std::string_view::npos ? line.size() : tab;
    if (count == N) {
      return N + 1;
    }
    fields[count++] = line.substr(begin, stop - begin);
    if (tab == std::string_view::npos) {
      return count;
    }
    begin = tab + 1;
  }
}

std::string utcNow() {
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

std::string stringField(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_string()) {
    return {};
  }
  return it->get<std::string>();
}

class LineImporter {
 public:
  explicit LineImporter(const ImportOptions& options) : options_(options) {
    for (const auto& r : options.relations) {
      relations_.insert(relationUri(r));
    }
  }

  // Fills `edge` from the line; returns false when the line is filtered out. Throws
  // std::invalid_argument with the reason for a malformed line.
  bool parse(std::string_view line, DumpFormat format, Edge& edge) const {
    return format == DumpFormat::Dump ? parseDump(line, edge) : parseTriple(line, edge);
  }

 private:
  bool keepLanguages(std::string_view start, std::string_view end) const {
    if (options_.languages.empty()) {
      return true;
    }
    return options_.languages.contains(std::string(languageOf(start))) &&
           options_.languages.contains(std::string(languageOf(end)));
  }

  bool keepRelation(std::string_view rel) const {
    return relations_.empty() || relations_.contains(std::string(rel));
  }

  static void requireConcept(std::string_view uri, const char* column) {
    if (!ConceptUri::parse(uri)) {
      throw std::invalid_argument(std::string(column) + " '" + std::string(uri) +
                                  "' is not a concept URI (/c/<language>/<text>)");
    }
  }

  bool parseDump(std::string_view line, Edge& edge) const {
    std::array<std::string_view, 5> f;
    const auto n = splitTabs(line, f);
    if (n != 5) {
      throw std::invalid_argument(
          "expected 5 tab-separated columns (uri rel start end json), got " +
          std::string(n > 5 ? "more" : std::to_string(n)));
    }
    if (!f[0].starts_with("/a/[")) {
      throw std::invalid_argument("edge URI '" + std::string(f[0]) + "' does not start with /a/[");
    }
    if (!f[1].starts_with("/r/")) {
      throw std::invalid_argument("relation '" + std::string(f[1]) + "' does not start with /r/");
    }
    if (f[1] == "/r/ExternalURL") {
      return false;  // points outside ConceptNet; nothing a robot can reason with
    }
    requireConcept(f[2], "start");
    requireConcept(f[3], "end");
    if (!keepLanguages(f[2], f[3]) || !keepRelation(f[1])) {
      return false;
    }
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(f[4]);
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument(std::string("the json column is not JSON: ") + e.what());
    }
    if (!j.is_object()) {
      throw std::invalid_argument("the json column is not a JSON object");
    }
    double weight = 1.0;
    if (const auto w = j.find("weight"); w != j.end()) {
      if (!w->is_number()) {
        throw std::invalid_argument("weight is not a number");
      }
      weight = w->get<double>();
    }
    if (!std::isfinite(weight)) {
      throw std::invalid_argument("weight is not finite");
    }
    if (weight < options_.minWeight) {
      return false;
    }
    edge.uri = f[0];
    edge.rel = f[1];
    edge.start = f[2];
    edge.end = f[3];
    edge.weight = weight;
    edge.dataset = stringField(j, "dataset");
    edge.license = stringField(j, "license");
    const auto sources = j.find("sources");
    edge.sources = sources == j.end() ? std::string() : sources->dump();
    edge.surfaceText = stringField(j, "surfaceText");
    edge.surfaceStart = stringField(j, "surfaceStart");
    edge.surfaceEnd = stringField(j, "surfaceEnd");
    return true;
  }

  bool parseTriple(std::string_view line, Edge& edge) const {
    std::array<std::string_view, 4> f;
    const auto n = splitTabs(line, f);
    if (n != 3 && n != 4) {
      throw std::invalid_argument(
          "expected 3 or 4 tab-separated columns (rel head tail [label]), "
          "got " +
          std::string(n > 4 ? "more" : std::to_string(n)));
    }
    if (f[0].empty() || f[1].empty() || f[2].empty()) {
      throw std::invalid_argument("an empty column");
    }
    double weight = 1.0;
    if (n == 4) {
      try {
        std::size_t used = 0;
        weight = std::stod(std::string(f[3]), &used);
        if (used != f[3].size()) {
          throw std::invalid_argument("");
        }
      } catch (const std::exception&) {
        throw std::invalid_argument("label '" + std::string(f[3]) + "' is not a number");
      }
      // Li et al.'s evaluation files mark corrupted (false) triples with label 0.
      if (weight <= 0) {
        return false;
      }
    }
    edge = Edge{};
    edge.rel = relationUri(f[0]);
    edge.start = conceptUri(f[1], options_.triplesLanguage);
    edge.end = conceptUri(f[2], options_.triplesLanguage);
    if (!keepLanguages(edge.start, edge.end) || !keepRelation(edge.rel) ||
        weight < options_.minWeight) {
      return false;
    }
    edge.uri = assertionUri(edge.rel, edge.start, edge.end);
    edge.weight = weight;
    edge.dataset = options_.triplesDataset;
    edge.surfaceText =
        "[[" + std::string(f[1]) + "]] " + std::string(f[0]) + " [[" + std::string(f[2]) + "]]";
    edge.surfaceStart = f[1];
    edge.surfaceEnd = f[2];
    return true;
  }

  const ImportOptions& options_;
  std::set<std::string> relations_;
};

DumpFormat detect(std::string_view line) {
  std::size_t tabs = 0;
  for (const char c : line) {
    tabs += c == '\t' ? 1 : 0;
  }
  if (tabs >= 4 || line.starts_with("/a/[")) {
    return DumpFormat::Dump;
  }
  return tabs == 2 || tabs == 3 ? DumpFormat::Triples : DumpFormat::Auto;
}

}  // namespace

std::string toString(DumpFormat format) {
  switch (format) {
    case DumpFormat::Auto:
      return "auto";
    case DumpFormat::Dump:
      return "dump";
    case DumpFormat::Triples:
      return "triples";
  }
  return "?";
}

ImportReport importDump(ConceptStore& store, const std::filesystem::path& file,
                        const ImportOptions& options) {
  ImportReport report;
  report.file = file.string();
  report.format = options.format;
  LineReader reader(file);
  LineImporter importer(options);
  auto writer = store.writer();
  ImportProgress progress;
  progress.fileBytes = reader.fileBytes();
  auto tell = [&] {
    if (options.progress) {
      progress.lines = report.lines;
      progress.added = report.added;
      progress.bytesRead = reader.bytesRead();
      options.progress(progress);
    }
  };
  std::string_view line;
  Edge edge;
  while (reader.next(line)) {
    ++report.lines;
    if (options.progressEvery > 0 && report.lines % options.progressEvery == 0) {
      tell();
    }
    if (line.empty()) {
      continue;
    }
    DumpFormat format = report.format == DumpFormat::Auto ? detect(line) : report.format;
    try {
      if (format == DumpFormat::Auto) {
        throw std::invalid_argument(
            "neither a dump line (uri rel start end json) nor a triple (rel head tail); the "
            "format is taken from the first line that is one of them");
      }
      report.format = format;
      if (!importer.parse(line, format, edge)) {
        ++report.filtered;
        continue;
      }
    } catch (const std::invalid_argument& e) {
      ++report.malformed;
      if (report.problems.size() < options.maxProblems) {
        report.problems.push_back({reader.lineNumber(), e.what()});
      }
      continue;
    }
    if (writer.add(edge)) {
      ++report.added;
    } else {
      ++report.duplicates;
    }
  }
  ImportRecord record;
  record.source = std::filesystem::absolute(file).string();
  record.format = toString(report.format);
  record.finishedAt = utcNow();
  record.lines = report.lines;
  record.added = report.added;
  record.duplicates = report.duplicates;
  record.filtered = report.filtered;
  record.malformed = report.malformed;
  writer.record(record);
  writer.commit();
  tell();
  return report;
}

}  // namespace knowteam::commonsense
