#include "Journal.hpp"

#include <fstream>
#include <sstream>
#include <zlib.h>

#include "knowteam/core/Error.hpp"

namespace knowteam::kb {

namespace {

constexpr std::string_view kHeader = "knowteam-kb-journal 2";
constexpr std::string_view kVersion1 = "knowteam-kb-journal 1\n";

std::vector<std::string> payloadsOf(const std::vector<Operation>& records) {
  std::vector<std::string> out;
  out.reserve(records.size());
  for (const auto& op : records) {
    out.push_back(toJson(op).dump());
  }
  return out;
}

std::string crcHex(std::string_view payload) {
  const auto crc =
      crc32(0L, reinterpret_cast<const Bytef*>(payload.data()), static_cast<uInt>(payload.size()));
  char buffer[9];
  std::snprintf(buffer, sizeof buffer, "%08lx", static_cast<unsigned long>(crc));
  return buffer;
}

// Version 1 (until 2026-12): "<crc32> <json>" lines without sequence numbers. Read once, then
// rewritten as version 2; a damaged record stops reading as in version 2.
JournalContents readVersion1(const std::filesystem::path& path, const std::string& text) {
  JournalContents contents;
  contents.oldFormat = true;
  std::istringstream in(text.substr(kVersion1.size()));
  std::size_t lineNumber = 1;
  for (std::string line; std::getline(in, line);) {
    ++lineNumber;
    if (line.empty()) {
      continue;
    }
    std::string why;
    if (line.size() < 10 || line[8] != ' ' || crcHex(line.substr(9)) != line.substr(0, 8)) {
      why = "checksum mismatch";
    } else {
      try {
        contents.records.push_back(operationFromJson(nlohmann::json::parse(line.substr(9))));
        contents.lines.push_back(lineNumber);
        continue;
      } catch (const std::exception& e) {
        why = e.what();
      }
    }
    contents.damage = path.string() + ":" + std::to_string(lineNumber) + ": " + why +
                      "; kept the " + std::to_string(contents.records.size()) +
                      " records before it";
    break;
  }
  return contents;
}

}  // namespace

JournalContents Journal::read(const std::filesystem::path& path) {
  {
    std::ifstream in(path, std::ios::binary);
    std::string first(kVersion1.size(), '\0');
    if (in && in.read(first.data(), static_cast<std::streamsize>(first.size())) &&
        first == kVersion1) {
      std::stringstream all;
      all << std::ifstream(path, std::ios::binary).rdbuf();
      return readVersion1(path, all.str());
    }
  }
  JournalContents contents;
  contents.file = RecordFile::read(path, kHeader);
  contents.damage = contents.file.damage;
  for (std::size_t i = 0; i < contents.file.payloads.size(); ++i) {
    try {
      contents.records.push_back(
          operationFromJson(nlohmann::json::parse(contents.file.payloads[i])));
    } catch (const std::exception& e) {
      // Intact on disk (its checksum holds) but no record: written by something else.
      throw InputError(std::string("journal record is not an operation: ") + e.what(),
                       Location{path.string(), contents.file.lines[i]});
    }
    contents.lines.push_back(contents.file.lines[i]);
  }
  return contents;
}

void Journal::write(const std::filesystem::path& path, const std::vector<Operation>& records,
                    bool sync) {
  const auto staging = std::filesystem::path(path.string() + ".saving");
  std::filesystem::remove(staging);
  {
    RecordFile file(staging, kHeader, RecordFileContents{}, sync);
    file.rewrite(payloadsOf(records), 1);
  }
  std::error_code ec;
  std::filesystem::rename(staging, path, ec);
  if (ec) {
    throw SystemError("cannot replace the journal: " + ec.message(), Location{path.string()});
  }
}

namespace {
RecordFile openForAppending(const std::filesystem::path& path, const JournalContents& contents,
                            bool sync) {
  if (!contents.oldFormat) {
    return RecordFile(path, kHeader, contents.file, sync);
  }
  if (contents.damage) {
    std::filesystem::copy_file(path, path.string() + ".damaged-version-1",
                               std::filesystem::copy_options::overwrite_existing);
  }
  Journal::write(path, contents.records, sync);
  return RecordFile(path, kHeader, RecordFile::read(path, kHeader), sync);
}
}  // namespace

Journal::Journal(std::filesystem::path path, const JournalContents& contents, bool sync)
    : file_(openForAppending(path, contents, sync)) {}

void Journal::append(const Operation& op, bool sync) {
  file_.append(toJson(op).dump(), sync);
}

void Journal::rewrite(const std::vector<Operation>& records) {
  file_.rewrite(payloadsOf(records), file_.nextSequence());
}

}  // namespace knowteam::kb
