#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>
#include <zlib.h>

namespace knowteam::commonsense {

// Reads a text file line by line through zlib, which passes plain files through unchanged, so
// .csv and .csv.gz are read by the same code. Memory stays bounded by the longest line.
class LineReader {
 public:
  explicit LineReader(const std::filesystem::path& file);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // The next line without its '\n' (and without a '\r' before it); false at the end of the file.
  // Throws knowteam::InputError naming the file and line when the data cannot be decompressed.
  bool next(std::string_view& line);
  std::uint64_t lineNumber() const { return lineNumber_; }
  // Bytes of the file (compressed bytes for .gz) consumed so far, and the file's size.
  std::uint64_t bytesRead() const;
  std::uint64_t fileBytes() const { return fileBytes_; }

 private:
  bool fill();

  std::filesystem::path file_;
  gzFile gz_ = nullptr;
  std::vector<char> buffer_;
  std::size_t begin_ = 0;
  std::size_t end_ = 0;
  bool eof_ = false;
  std::string carry_;  // a line that spans two reads
  std::uint64_t lineNumber_ = 0;
  std::uint64_t fileBytes_ = 0;
};

}  // namespace knowteam::commonsense
