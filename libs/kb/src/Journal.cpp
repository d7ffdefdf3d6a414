#include "Journal.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <zlib.h>

#include "knowteam/core/Error.hpp"

namespace knowteam::kb {

namespace {

constexpr std::string_view kHeader = "knowteam-kb-journal 1\n";

std::string checksum(std::string_view payload) {
  const auto crc =
      crc32(0L, reinterpret_cast<const Bytef*>(payload.data()), static_cast<uInt>(payload.size()));
  char buffer[9];
  std::snprintf(buffer, sizeof buffer, "%08lx", static_cast<unsigned long>(crc));
  return buffer;
}

std::string recordLine(const Operation& op) {
  const auto payload = toJson(op).dump();
  return checksum(payload) + " " + payload + "\n";
}

void writeAll(int fd, std::string_view data, const std::filesystem::path& path) {
  while (!data.empty()) {
    const auto n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      throw SystemError(std::string("cannot write the journal: ") + std::strerror(errno),
                        Location{path.string()});
    }
    data.remove_prefix(static_cast<std::size_t>(n));
  }
}

// Why `line` (without its newline) is not an intact record, or empty if it is one.
std::string damage(std::string_view line, Operation* op) {
  if (line.size() < 10 || line[8] != ' ') {
    return "record too short or without checksum";
  }
  const auto payload = line.substr(9);
  if (checksum(payload) != line.substr(0, 8)) {
    return "checksum mismatch";
  }
  try {
    *op = operationFromJson(nlohmann::json::parse(payload));
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

}  // namespace

JournalContents Journal::read(const std::filesystem::path& path) {
  JournalContents contents;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return contents;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (text.empty()) {
    return contents;
  }
  if (text.compare(0, kHeader.size(), kHeader) != 0) {
    if (kHeader.compare(0, text.size(), text) == 0) {
      contents.tornTail = "line 1: torn header";  // the crash hit while the header was written
      return contents;
    }
    throw InputError("not a knowteam knowledge-base journal (bad header)",
                     Location{path.string(), 1});
  }
  std::size_t pos = kHeader.size();
  contents.goodBytes = pos;
  std::size_t lineNumber = 1;
  while (pos < text.size()) {
    ++lineNumber;
    const auto end = text.find('\n', pos);
    const bool last = end == std::string::npos || end + 1 == text.size();
    if (end == std::string::npos) {
      contents.tornTail = "line " + std::to_string(lineNumber) + ": record without its newline";
      break;
    }
    Operation op;
    const auto why = damage(std::string_view(text).substr(pos, end - pos), &op);
    if (!why.empty()) {
      if (last) {
        contents.tornTail = "line " + std::to_string(lineNumber) + ": " + why;
        break;
      }
      throw InputError("damaged journal record (" + why + ") before the end of the journal",
                       Location{path.string(), lineNumber});
    }
    contents.records.push_back(std::move(op));
    contents.lines.push_back(lineNumber);
    pos = end + 1;
    contents.goodBytes = pos;
  }
  return contents;
}

void Journal::write(const std::filesystem::path& path, const std::vector<Operation>& records,
                    bool sync) {
  const auto temporary = std::filesystem::path(path.string() + ".tmp");
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw SystemError(std::string("cannot create the journal: ") + std::strerror(errno),
                      Location{temporary.string()});
  }
  std::string data(kHeader);
  for (const auto& op : records) {
    data += recordLine(op);
  }
  try {
    writeAll(fd, data, temporary);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (sync) {
    ::fdatasync(fd);
  }
  ::close(fd);
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    throw SystemError("cannot replace the journal: " + ec.message(), Location{path.string()});
  }
}

Journal::Journal(std::filesystem::path path, std::uintmax_t goodBytes, bool sync)
    : path_(std::move(path)), sync_(sync) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw SystemError(std::string("cannot open the journal: ") + std::strerror(errno),
                      Location{path_.string()});
  }
  if (::ftruncate(fd_, static_cast<off_t>(goodBytes)) != 0 || ::lseek(fd_, 0, SEEK_END) < 0) {
    const std::string reason = std::strerror(errno);
    ::close(fd_);
    throw SystemError("cannot prepare the journal for appending: " + reason,
                      Location{path_.string()});
  }
  if (goodBytes == 0) {
    writeAll(fd_, kHeader, path_);
  }
}

Journal::~Journal() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

void Journal::append(const Operation& op) {
  writeAll(fd_, recordLine(op), path_);  // one write per record: a crash tears only the last
  if (sync_) {
    ::fdatasync(fd_);
  }
}

}  // namespace knowteam::kb
