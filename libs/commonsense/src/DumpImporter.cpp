#include "knowteam/commonsense/DumpImporter.hpp"

#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "ConceptIds.hpp"
#include "DumpJson.hpp"
#include "LineReader.hpp"
#include "knowteam/commonsense/ConceptNormaliser.hpp"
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

// Empties the fields a line may leave out, keeping their memory for the next line.
void clearOptional(Edge& edge) {
  edge.dataset.clear();
  edge.license.clear();
  edge.sources.clear();
  edge.surfaceText.clear();
  edge.surfaceStart.clear();
  edge.surfaceEnd.clear();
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

  // ConceptUri::parse(uri) succeeds, without building its parts.
  static bool isConceptUri(std::string_view uri) {
    if (!uri.starts_with("/c/")) {
      return false;
    }
    uri.remove_prefix(3);
    const auto slash = uri.find('/');
    return slash != 0 && slash != std::string_view::npos && slash + 1 < uri.size() &&
           uri[slash + 1] != '/';
  }

  static void requireConcept(std::string_view uri, const char* column) {
    if (!isConceptUri(uri)) {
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
    clearOptional(edge);
    double weight = 1.0;
    scanDumpJson(f[4], edge, weight);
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
      const auto [ptr, ec] = std::from_chars(f[3].data(), f[3].data() + f[3].size(), weight);
      if (ec != std::errc() || ptr != f[3].data() + f[3].size() || !std::isfinite(weight)) {
        throw std::invalid_argument("label '" + std::string(f[3]) + "' is not a number");
      }
      // Li et al.'s evaluation files mark corrupted (false) triples with label 0.
      if (weight <= 0) {
        return false;
      }
    }
    clearOptional(edge);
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

namespace {

// Lines are read and parsed on a thread of their own and handed over in batches to the caller's
// thread, which writes them into SQLite: the two halves take about the same time.
// A concept first seen in this batch, when the reading thread keeps the ids (empty store).
struct NewConcept {
  std::int64_t id = 0;
  std::int64_t root = 0;  // the first id of its term
  std::string uri, term, language, norm;
};

struct Batch {
  std::vector<Edge> edges;  // edges[0, count) are this batch's; the rest keep their memory
  std::size_t count = 0;
  // With ids kept by the reading thread: the (start, end) ids of edges[i], and the new concepts
  // concepts[0, newConcepts).
  std::vector<std::pair<std::int64_t, std::int64_t>> ids;
  std::vector<NewConcept> concepts;
  std::size_t newConcepts = 0;
  std::uint64_t lines = 0;      // lines read when the batch was closed
  std::uint64_t bytesRead = 0;  // file bytes consumed then
  bool progressPoint = false;   // closed at a multiple of progressEvery
};

class BatchQueue {
 public:
  explicit BatchQueue(std::size_t batches) {
    for (std::size_t i = 0; i < batches; ++i) {
      free_.push_back(std::make_unique<Batch>());
    }
  }

  // Producer: an empty batch to fill; nullptr once the consumer gave up.
  std::unique_ptr<Batch> takeFree() { return take(free_); }
  void putFull(std::unique_ptr<Batch> b) { put(full_, std::move(b)); }
  // Producer: no more batches.
  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    changed_.notify_all();
  }
  // Consumer: the next filled batch; nullptr when the producer closed and all are taken.
  std::unique_ptr<Batch> takeFull() { return take(full_); }
  void putFree(std::unique_ptr<Batch> b) { put(free_, std::move(b)); }
  // Consumer: stop the producer.
  void cancel() {
    std::lock_guard lock(mutex_);
    cancelled_ = true;
    changed_.notify_all();
  }

 private:
  std::unique_ptr<Batch> take(std::deque<std::unique_ptr<Batch>>& from) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock,
                  [&] { return !from.empty() || cancelled_ || (closed_ && &from == &full_); });
    if (cancelled_ || from.empty()) {
      return nullptr;
    }
    auto b = std::move(from.front());
    from.pop_front();
    return b;
  }
  void put(std::deque<std::unique_ptr<Batch>>& to, std::unique_ptr<Batch> b) {
    std::lock_guard lock(mutex_);
    to.push_back(std::move(b));
    changed_.notify_all();
  }

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::unique_ptr<Batch>> free_, full_;
  bool closed_ = false;
  bool cancelled_ = false;
};

constexpr std::size_t kBatchEdges = 2048;
constexpr std::uint64_t kBatchLines = 16384;
constexpr std::size_t kBatches = 4;

// Concept ids for a writer into an empty store, kept on the reading thread so that the writing
// thread only runs SQLite.
class Interner {
 public:
  std::int64_t id(const std::string& uri, Batch& batch) {
    if (const auto known = ids_.find(uri); known != 0) {
      return known;
    }
    const auto id = ids_.add(uri);
    if (batch.concepts.size() == batch.newConcepts) {
      batch.concepts.emplace_back();
    }
    NewConcept& c = batch.concepts[batch.newConcepts++];
    c.id = id;
    c.uri = uri;
    // The importer checked the URI: /c/<language>/<text>[/...].
    const std::string_view rest = std::string_view(uri).substr(3);
    const auto slash = rest.find('/');
    const auto textEnd = rest.find('/', slash + 1);
    c.language.assign(rest.substr(0, slash));
    c.term.assign(std::string_view(uri).substr(
        0, textEnd == std::string_view::npos ? uri.size() : textEnd + 3));
    c.norm = normaliser_.normaliseUri(uri);
    c.root = roots_.find(c.term);
    if (c.root == 0) {
      c.root = id;
      roots_.put(c.term, id);
    }
    return id;
  }

 private:
  ConceptIds ids_;
  ConceptIds roots_;  // term -> the id of its first concept
  ConceptNormaliser normaliser_;
};

// Reads every line of `reader` into batches; fills the producer's half of `report`. With an
// interner, gives each edge its concept ids.
void produce(LineReader& reader, const ImportOptions& options, BatchQueue& queue,
             ImportReport& report, Interner* interner) {
  LineImporter importer(options);
  std::string_view line;
  bool eof = false;
  while (!eof) {
    auto batch = queue.takeFree();
    if (!batch) {
      return;
    }
    batch->count = 0;
    batch->newConcepts = 0;
    batch->progressPoint = false;
    const auto firstLine = report.lines;
    while (batch->count < kBatchEdges && report.lines - firstLine < kBatchLines) {
      if (!reader.next(line)) {
        eof = true;
        break;
      }
      ++report.lines;
      const bool point = options.progressEvery > 0 && report.lines % options.progressEvery == 0;
      if (!line.empty()) {
        const DumpFormat format = report.format == DumpFormat::Auto ? detect(line) : report.format;
        if (batch->edges.size() == batch->count) {
          batch->edges.emplace_back();
        }
        try {
          if (format == DumpFormat::Auto) {
            throw std::invalid_argument(
                "neither a dump line (uri rel start end json) nor a triple (rel head tail); the "
                "format is taken from the first line that is one of them");
          }
          report.format = format;
          if (importer.parse(line, format, batch->edges[batch->count])) {
            if (interner != nullptr) {
              const Edge& e = batch->edges[batch->count];
              if (batch->ids.size() == batch->count) {
                batch->ids.emplace_back();
              }
              batch->ids[batch->count] = {interner->id(e.start, *batch),
                                          interner->id(e.end, *batch)};
            }
            ++batch->count;
          } else {
            ++report.filtered;
          }
        } catch (const std::invalid_argument& e) {
          ++report.malformed;
          if (report.problems.size() < options.maxProblems) {
            report.problems.push_back({reader.lineNumber(), e.what()});
          }
        }
      }
      if (point) {
        batch->progressPoint = true;
        break;
      }
    }
    batch->lines = report.lines;
    batch->bytesRead = reader.bytesRead();
    queue.putFull(std::move(batch));
  }
}

}  // namespace

ImportReport importDump(ConceptStore& store, const std::filesystem::path& file,
                        const ImportOptions& options) {
  ImportReport report;
  report.file = file.string();
  report.format = options.format;
  LineReader reader(file);
  auto writer = store.writer();
  ImportProgress progress;
  progress.fileBytes = reader.fileBytes();
  auto tell = [&] {
    if (options.progress) {
      progress.added = report.added;
      options.progress(progress);
    }
  };
  BatchQueue queue(kBatches);
  ImportReport read;  // the reading thread's half: lines, format, filtered, malformed, problems
  read.format = options.format;
  std::exception_ptr readError;
  // Into an empty store the reading thread keeps the concept ids.
  std::unique_ptr<Interner> interner = writer.bulk() ? std::make_unique<Interner>() : nullptr;
  std::thread reading([&] {
    try {
      produce(reader, options, queue, read, interner.get());
    } catch (...) {
      readError = std::current_exception();
    }
    queue.close();
  });
  try {
    while (auto batch = queue.takeFull()) {
      if (interner) {
        for (std::size_t i = 0; i < batch->newConcepts; ++i) {
          const auto& c = batch->concepts[i];
          writer.addConcept(c.id, c.uri, c.term, c.language, c.norm, c.root);
        }
        for (std::size_t i = 0; i < batch->count; ++i) {
          writer.addEdge(batch->edges[i], batch->ids[i].first, batch->ids[i].second);
        }
        report.added += batch->count;  // copies within the file are found by settle()
      } else {
        for (std::size_t i = 0; i < batch->count; ++i) {
          if (writer.add(batch->edges[i])) {
            ++report.added;
          } else {
            ++report.duplicates;
          }
        }
      }
      progress.lines = batch->lines;
      progress.bytesRead = batch->bytesRead;
      if (batch->progressPoint) {
        tell();
      }
      queue.putFree(std::move(batch));
    }
  } catch (...) {
    queue.cancel();
    reading.join();
    throw;  // the writer rolls back
  }
  reading.join();
  if (readError) {
    std::rethrow_exception(readError);  // the writer rolls back
  }
  report.format = read.format;
  report.lines = read.lines;
  report.filtered = read.filtered;
  report.malformed = read.malformed;
  report.problems = std::move(read.problems);
  const auto copies = writer.settle();
  report.added -= copies;
  report.duplicates += copies;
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
  progress.lines = report.lines;
  progress.bytesRead = reader.bytesRead();
  tell();
  return report;
}

}  // namespace knowteam::commonsense
