#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "Operation.hpp"
#include "knowteam/core/RecordFile.hpp"

namespace knowteam::kb {

// What reading a journal found (docs/formats/journal.md).
struct JournalContents {
  std::vector<Operation> records;
  std::vector<std::size_t> lines;  // the file line of each record, for errors
  // Set when reading stopped early (a torn last record, a damaged or missing record anywhere):
  // what, where and what was kept. The file as it was is kept aside before anything is cut.
  std::optional<std::string> damage;
  RecordFileContents file;  // for opening it for appending
  bool oldFormat = false;   // version 1 (no sequence numbers): rewritten as version 2 on open
};

// The knowledge base's journal: one checksummed, numbered JSON record per change, on RecordFile.
class Journal {
 public:
  // Reads `path` (a missing, empty or header-only file is an empty journal). Throws InputError
  // naming the file and line for a file that is no journal.
  static JournalContents read(const std::filesystem::path& path);
  // Writes `records` as a complete journal to `path`, replacing it atomically.
  static void write(const std::filesystem::path& path, const std::vector<Operation>& records,
                    bool sync);

  // Opens for appending after read(): a damaged file is kept aside first, then cut to what was
  // kept; a version 1 journal is rewritten as version 2.
  Journal(std::filesystem::path path, const JournalContents& contents, bool sync);

  void append(const Operation& op, bool sync = true);
  // Replaces the file by `records` (a snapshot of what is live), numbered on from the last
  // record, atomically.
  void rewrite(const std::vector<Operation>& records);
  std::uintmax_t size() const { return file_.size(); }
  const std::filesystem::path& path() const { return file_.path(); }

 private:
  RecordFile file_;
};

}  // namespace knowteam::kb
