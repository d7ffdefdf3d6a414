#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace knowteam {

// What RecordFile::read found: the intact records at the front of the file, and what was wrong
// after them, if anything.
struct RecordFileContents {
  std::vector<std::string> payloads;
  std::vector<std::uint64_t> sequences;
  std::vector<std::size_t> lines;  // file line of each record (the header is line 1)
  std::uint64_t nextSequence = 1;  // after the last kept record
  std::uintmax_t goodBytes = 0;    // length of the kept prefix
  // What was wrong, where (file:line) and what was kept, e.g. "kb.journal:7: checksum mismatch;
  // kept records 1-5 (lines 2-6), dropped 3 lines after them (lines 7-9); the file as it was is
  // kept as kb.journal.damaged-1".
  std::optional<std::string> damage;
  // Where the RecordFile constructor copies the damaged file before it truncates it.
  std::optional<std::filesystem::path> keptAside;
};

// An append-only, crash-safe file of text records, one a line:
//
//   <header line, given by the user, e.g. "knowteam-kb-journal 2">
//   <sequence> <crc32 of "<sequence> <payload>", 8 lowercase hex digits> <payload>
//
// Sequence numbers increase by 1 per record over the life of the file, across rewrite() too
// (a rewrite may start anywhere, e.g. a snapshot of records 1..k written as record k+1), so a
// deleted or repeated record is noticed. Reading stops at the first record that is not intact
// (torn, corrupted, out of sequence); what came before it is kept, and the file as it was is
// copied aside before it is truncated, never silently cut away. Blank lines are harmless.
// Not thread-safe: one owner appends.
class RecordFile {
 public:
  // Missing or empty file: no records. A torn header (a crash while the file was created): no
  // records, damage noted. Another first line: InputError (file, line 1), nothing changed.
  static RecordFileContents read(const std::filesystem::path& path, std::string_view header);

  // Opens for appending after read(): if the read found damage, first copies the file as it was
  // to contents.keptAside ("<file>.damaged-<N>", fsync'd), only then truncates it to goodBytes.
  // Writes the header into a new or empty file. `sync`: fdatasync after every write.
  RecordFile(std::filesystem::path path, std::string_view header,
             const RecordFileContents& contents, bool sync);
  ~RecordFile();
  RecordFile(RecordFile&& other) noexcept;
  RecordFile& operator=(RecordFile&& other) noexcept;
  RecordFile(const RecordFile&) = delete;
  RecordFile& operator=(const RecordFile&) = delete;

  // Appends one record with one write(), then fdatasync if the file syncs and `syncThis` (a
  // caller may leave out the sync for records it can afford to lose in a power cut, not in a
  // crash of the process). Returns its sequence number. A payload with a newline: InputError.
  std::uint64_t append(std::string_view payload, bool syncThis = true);

  // Replaces the whole file atomically ("<file>.tmp", fdatasync, rename, fsync of the directory)
  // by these payloads numbered from firstSequence; appending continues after them.
  void rewrite(const std::vector<std::string>& payloads, std::uint64_t firstSequence);

  std::uintmax_t size() const { return size_; }  // bytes, for "compact by size"
  std::uint64_t nextSequence() const { return nextSequence_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  void close() noexcept;

  std::filesystem::path path_;
  std::string header_;
  bool sync_ = true;
  int fd_ = -1;
  std::uintmax_t size_ = 0;
  std::uint64_t nextSequence_ = 1;
};

}  // namespace knowteam
