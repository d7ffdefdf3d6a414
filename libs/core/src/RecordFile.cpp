#include "knowteam/core/RecordFile.hpp"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>
#include <zlib.h>

#include "knowteam/core/Error.hpp"

namespace knowteam {

namespace {

namespace fs = std::filesystem;

Location at(const fs::path& path, std::size_t line = 0) {
  return Location{path.string(), line};
}

std::string systemReason() {
  return std::strerror(errno);
}

// Owns a file descriptor for the length of one operation.
class OpenFile {
 public:
  OpenFile(const fs::path& path, int flags, const char* what)
      : fd_(::open(path.c_str(), flags, 0644)) {
    if (fd_ < 0) {
      throw SystemError(std::string("cannot open ") + what + ": " + systemReason(), at(path));
    }
  }
  ~OpenFile() {
    if (fd_ >= 0) {
      ::close(fd_);
    }
  }
  OpenFile(const OpenFile&) = delete;
  OpenFile& operator=(const OpenFile&) = delete;
  int get() const { return fd_; }
  int release() { return std::exchange(fd_, -1); }

 private:
  int fd_;
};

void writeAll(int fd, std::string_view data, const fs::path& path) {
  while (!data.empty()) {
    const auto n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      throw SystemError("cannot write: " + systemReason(), at(path));
    }
    data.remove_prefix(static_cast<std::size_t>(n));
  }
}

void syncData(int fd, const fs::path& path) {
  if (::fdatasync(fd) != 0) {
    throw SystemError("cannot sync: " + systemReason(), at(path));
  }
}

// A new or renamed file survives a power cut only once its directory entry is on disk too.
void syncDirectory(const fs::path& file) {
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  const OpenFile d(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC, "the directory");
  if (::fsync(d.get()) != 0) {
    throw SystemError("cannot sync the directory: " + systemReason(), at(dir));
  }
}

std::uint32_t checksumOf(std::string_view sequence, std::string_view payload) {
  const auto add = [](uLong crc, std::string_view part) {
    return crc32(crc, reinterpret_cast<const Bytef*>(part.data()), static_cast<uInt>(part.size()));
  };
  return static_cast<std::uint32_t>(add(add(add(0L, sequence), " "), payload));
}

std::string hex8(std::uint32_t value) {
  char buffer[9];
  std::snprintf(buffer, sizeof buffer, "%08x", value);
  return buffer;
}

std::string recordLine(std::uint64_t sequence, std::string_view payload) {
  const std::string number = std::to_string(sequence);
  std::string line = number + " " + hex8(checksumOf(number, payload)) + " ";
  line.append(payload);
  line += '\n';
  return line;
}

void requireOneLine(std::string_view payload, const fs::path& path) {
  if (payload.find('\n') != std::string_view::npos) {
    throw InputError("a record must be one line; this payload holds a newline", at(path));
  }
}

void requireHeader(std::string_view header, const fs::path& path) {
  if (header.empty() || header.find('\n') != std::string_view::npos) {
    throw InputError("a record file's header must be one non-empty line", at(path));
  }
}

std::optional<std::string> readWhole(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (!fs::exists(path)) {
      return std::nullopt;
    }
    throw SystemError("cannot read: " + systemReason(), at(path));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return std::move(buffer).str();
}

struct Record {
  std::uint64_t sequence = 0;
  std::string_view payload;
};

bool isLowerHex(std::string_view text) {
  return text.find_first_not_of("0123456789abcdef") == std::string_view::npos;
}

// Why `line` (without its newline) is no intact record, or empty if it is one.
std::string parseRecord(std::string_view line, Record& record) {
  const auto space = line.find(' ');
  const std::string_view number = line.substr(0, space);
  const auto [end, ec] =
      std::from_chars(number.data(), number.data() + number.size(), record.sequence);
  if (space == std::string_view::npos || number.empty() || ec != std::errc{} ||
      end != number.data() + number.size() || record.sequence == 0) {
    return "not a record (it does not start with a sequence number)";
  }
  if (line.size() < space + 10 || line[space + 9] != ' ' ||
      !isLowerHex(line.substr(space + 1, 8))) {
    return "not a record (no checksum after the sequence number)";
  }
  record.payload = line.substr(space + 10);
  if (hex8(checksumOf(number, record.payload)) != line.substr(space + 1, 8)) {
    return "checksum mismatch";
  }
  return {};
}

std::string sequenceProblem(std::uint64_t previous, std::uint64_t sequence) {
  if (sequence == previous + 1) {
    return {};
  }
  return std::string(sequence > previous ? "sequence gap" : "sequence out of order") + ": record " +
         std::to_string(sequence) + " follows record " + std::to_string(previous);
}

// Lines from `pos` on that are not blank, a last one without newline included.
std::size_t countLines(std::string_view text, std::size_t pos) {
  std::size_t count = 0;
  while (pos < text.size()) {
    const auto end = std::min(text.find('\n', pos), text.size());
    count += end > pos ? 1 : 0;
    pos = end + 1;
  }
  return count;
}

fs::path firstFreeAside(const fs::path& path) {
  for (unsigned n = 1;; ++n) {
    fs::path candidate = path.string() + ".damaged-" + std::to_string(n);
    if (!fs::exists(candidate)) {
      return candidate;
    }
  }
}

std::string keptPart(const RecordFileContents& c) {
  if (c.sequences.empty()) {
    return "kept no records";
  }
  if (c.sequences.size() == 1) {
    return "kept record " + std::to_string(c.sequences.front()) + " (line " +
           std::to_string(c.lines.front()) + ")";
  }
  return "kept records " + std::to_string(c.sequences.front()) + "-" +
         std::to_string(c.sequences.back()) + " (lines " + std::to_string(c.lines.front()) + "-" +
         std::to_string(c.lines.back()) + ")";
}

void noteDamage(RecordFileContents& c, const fs::path& path, std::size_t line,
                const std::string& why, std::size_t droppedLines) {
  c.keptAside = firstFreeAside(path);
  std::string text = path.string() + ":" + std::to_string(line) + ": " + why + "; " + keptPart(c);
  if (droppedLines > 0) {
    text += ", dropped " + std::to_string(droppedLines) + (droppedLines == 1 ? " line" : " lines") +
            " from line " + std::to_string(line) + " on";
  }
  c.damage = text + "; the file as it was is kept as " + c.keptAside->string();
}

void readRecords(std::string_view text, std::size_t pos, const fs::path& path,
                 RecordFileContents& c) {
  std::size_t lineNumber = 1;
  while (pos < text.size()) {
    ++lineNumber;
    const auto end = text.find('\n', pos);
    if (end == std::string_view::npos) {
      noteDamage(c, path, lineNumber, "torn last line (no newline: a write cut short)",
                 countLines(text, pos));
      return;
    }
    const auto line = text.substr(pos, end - pos);
    if (!line.empty()) {  // blank lines are harmless
      Record record;
      std::string why = parseRecord(line, record);
      if (why.empty() && !c.sequences.empty()) {
        why = sequenceProblem(c.sequences.back(), record.sequence);
      }
      if (!why.empty()) {
        noteDamage(c, path, lineNumber, why, countLines(text, pos));
        return;
      }
      c.payloads.emplace_back(record.payload);
      c.sequences.push_back(record.sequence);
      c.lines.push_back(lineNumber);
      c.nextSequence = record.sequence + 1;
    }
    pos = end + 1;
    c.goodBytes = pos;
  }
}

std::string firstLineOf(std::string_view text) {
  const auto line = text.substr(0, text.find('\n'));
  return line.size() <= 60 ? std::string(line) : std::string(line.substr(0, 60)) + "...";
}

// Copies the damaged file as it was, durably, before anything truncates it.
void keepAside(const fs::path& path, const fs::path& aside) {
  const auto text = readWhole(path);
  const OpenFile out(aside, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC,
                     "the copy of the damaged file");
  writeAll(out.get(), text.value_or(""), aside);
  if (::fsync(out.get()) != 0) {
    throw SystemError("cannot sync the copy of the damaged file: " + systemReason(), at(aside));
  }
  syncDirectory(aside);
}

}  // namespace

RecordFileContents RecordFile::read(const fs::path& path, std::string_view header) {
  requireHeader(header, path);
  RecordFileContents contents;
  const auto text = readWhole(path);
  if (!text || text->empty()) {
    return contents;
  }
  const std::string headerLine = std::string(header) + "\n";
  if (!text->starts_with(headerLine)) {
    if (headerLine.starts_with(*text)) {  // the crash hit while the file was being created
      noteDamage(contents, path, 1, "torn header", 0);
      return contents;
    }
    throw InputError("not a '" + std::string(header) + "' file: its first line reads '" +
                         firstLineOf(*text) + "'",
                     at(path, 1));
  }
  contents.goodBytes = headerLine.size();
  readRecords(*text, headerLine.size(), path, contents);
  return contents;
}

RecordFile::RecordFile(fs::path path, std::string_view header, const RecordFileContents& contents,
                       bool sync)
    : path_(std::move(path)), header_(header), sync_(sync), nextSequence_(contents.nextSequence) {
  requireHeader(header_, path_);
  if (contents.damage && contents.keptAside) {
    keepAside(path_, *contents.keptAside);
  }
  OpenFile file(path_, O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, "the record file");
  struct stat status {};
  if (::fstat(file.get(), &status) != 0) {
    throw SystemError("cannot inspect: " + systemReason(), at(path_));
  }
  const auto current = static_cast<std::uintmax_t>(status.st_size);
  if (current != contents.goodBytes && !contents.damage) {
    throw StateError("the file changed since it was read (" + std::to_string(current) +
                         " bytes, read " + std::to_string(contents.goodBytes) + ")",
                     at(path_));
  }
  if (current != contents.goodBytes &&
      ::ftruncate(file.get(), static_cast<off_t>(contents.goodBytes)) != 0) {
    throw SystemError("cannot truncate after the damage: " + systemReason(), at(path_));
  }
  size_ = contents.goodBytes;
  if (size_ == 0) {
    writeAll(file.get(), header_ + "\n", path_);
    size_ = header_.size() + 1;
  }
  if (sync_ && (current != size_)) {
    syncData(file.get(), path_);
    syncDirectory(path_);
  }
  fd_ = file.release();
}

RecordFile::~RecordFile() {
  close();
}

RecordFile::RecordFile(RecordFile&& other) noexcept
    : path_(std::move(other.path_)),
      header_(std::move(other.header_)),
      sync_(other.sync_),
      fd_(std::exchange(other.fd_, -1)),
      size_(other.size_),
      nextSequence_(other.nextSequence_) {}

RecordFile& RecordFile::operator=(RecordFile&& other) noexcept {
  if (this != &other) {
    close();
    path_ = std::move(other.path_);
    header_ = std::move(other.header_);
    sync_ = other.sync_;
    fd_ = std::exchange(other.fd_, -1);
    size_ = other.size_;
    nextSequence_ = other.nextSequence_;
  }
  return *this;
}

void RecordFile::close() noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

std::uint64_t RecordFile::append(std::string_view payload, bool syncThis) {
  requireOneLine(payload, path_);
  if (fd_ < 0) {
    throw StateError("the record file was moved away", at(path_));
  }
  const std::uint64_t sequence = nextSequence_;
  const std::string line = recordLine(sequence, payload);
  try {
    writeAll(fd_, line, path_);  // one write per record: a crash tears only the last line
  } catch (const SystemError&) {
    // A half-written record would hide every later one behind damage: take it back.
    [[maybe_unused]] const int ignored = ::ftruncate(fd_, static_cast<off_t>(size_));
    throw;
  }
  // Counted before the sync: the record is in the file even if the sync fails.
  size_ += line.size();
  ++nextSequence_;
  if (sync_ && syncThis) {
    syncData(fd_, path_);
  }
  return sequence;
}

void RecordFile::rewrite(const std::vector<std::string>& payloads, std::uint64_t firstSequence) {
  for (const auto& payload : payloads) {
    requireOneLine(payload, path_);
  }
  if (firstSequence == 0) {
    throw InputError("sequence numbers start at 1", at(path_));
  }
  std::string data = header_ + "\n";
  for (std::size_t i = 0; i < payloads.size(); ++i) {
    data += recordLine(firstSequence + i, payloads[i]);
  }
  const fs::path temporary = path_.string() + ".tmp";
  try {
    OpenFile out(temporary, O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC,
                 "the replacement file");
    writeAll(out.get(), data, temporary);
    if (sync_) {
      syncData(out.get(), temporary);
    }
    std::error_code ec;
    fs::rename(temporary, path_, ec);
    if (ec) {
      throw SystemError("cannot replace the file: " + ec.message(), at(path_));
    }
    // From here on the new file is the file: append to it even if the directory sync fails.
    close();
    fd_ = out.release();
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
  size_ = data.size();
  nextSequence_ = firstSequence + payloads.size();
  if (sync_) {
    syncDirectory(path_);
  }
}

}  // namespace knowteam
