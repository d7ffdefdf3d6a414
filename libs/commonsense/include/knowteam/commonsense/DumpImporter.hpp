#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "knowteam/commonsense/ConceptStore.hpp"

namespace knowteam::commonsense {

// The line formats the importer reads.
//   Dump:    ConceptNet's assertion dump, 5 tab-separated columns: uri rel start end json
//   Triples: CN-100K / Li et al. 2016, 3 or 4 columns: Rel head tail [label-or-weight]
enum class DumpFormat { Auto, Dump, Triples };

struct ImportProgress {
  std::uint64_t lines = 0;
  std::uint64_t added = 0;
  std::uint64_t bytesRead = 0;
  std::uint64_t fileBytes = 0;
};

struct ImportOptions {
  DumpFormat format =
      DumpFormat::Auto;  // Auto: from the first line that is a dump line or a triple
  // Keep an edge only when both of its concepts are in one of these languages (empty: all).
  std::set<std::string> languages;
  // Keep only these relations ("AtLocation" or "/r/AtLocation"; empty: all).
  std::set<std::string> relations;
  // Keep only edges whose weight is at least this.
  double minWeight = 0.0;
  // Triples have no URIs: their concepts get this language, their edges this dataset.
  std::string triplesLanguage = "en";
  std::string triplesDataset = "/d/cn100k";
  // How many malformed lines to keep in the report (all are counted).
  std::size_t maxProblems = 1000;
  // Called every `progressEvery` lines and once at the end.
  std::function<void(const ImportProgress&)> progress;
  std::uint64_t progressEvery = 100000;
};

struct ImportProblem {
  std::uint64_t line = 0;
  std::string message;
};

struct ImportReport {
  std::string file;
  DumpFormat format = DumpFormat::Auto;
  std::uint64_t lines = 0;       // lines read, blank ones included
  std::uint64_t added = 0;       // new edges
  std::uint64_t duplicates = 0;  // edges already in the store (by URI)
  std::uint64_t filtered = 0;    // left out by the filters (and ExternalURL edges)
  std::uint64_t malformed = 0;   // skipped, see problems
  std::vector<ImportProblem> problems;
};

// Streams a dump (plain or .gz) into the store in one transaction. A malformed line is reported
// with its line number and skipped; the rest is imported. An unreadable file (missing, corrupt
// compressed data) throws knowteam::InputError and leaves the store exactly as it was.
ImportReport importDump(ConceptStore& store, const std::filesystem::path& file,
                        const ImportOptions& options = {});

std::string toString(DumpFormat format);

}  // namespace knowteam::commonsense
