#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "Operation.hpp"

namespace knowteam::kb {

// What reading a journal found (docs/formats/journal.md).
struct JournalContents {
  std::vector<Operation> records;
  std::vector<std::size_t> lines;  // the file line of each record, for errors
  std::uintmax_t goodBytes = 0;    // length of the intact prefix
  // Set when the last record was torn (a crash while it was written): why, and on which line.
  std::optional<std::string> tornTail;
};

// An append-only file of operations, one checksummed JSON record per line. A torn last record is
// detected and dropped; damage anywhere else is an error, so nothing silently goes missing.
class Journal {
 public:
  // Reads `path` (a missing or empty file is an empty journal). Throws InputError naming the file
  // and line of a damaged record that is not the last.
  static JournalContents read(const std::filesystem::path& path);
  // Writes `records` as a complete journal, replacing `path` atomically (temporary + rename).
  static void write(const std::filesystem::path& path, const std::vector<Operation>& records,
                    bool sync);

  // Opens for appending; truncates to `goodBytes` first (dropping a torn tail) and writes the
  // header if the file is new.
  Journal(std::filesystem::path path, std::uintmax_t goodBytes, bool sync);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  void append(const Operation& op);
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  bool sync_ = true;
};

}  // namespace knowteam::kb
