#include "LineReader.hpp"

#include <cstring>

#include "knowteam/core/Error.hpp"

namespace knowteam::commonsense {

namespace {
constexpr std::size_t kChunk = 1 << 20;
}

LineReader::LineReader(const std::filesystem::path& file) : file_(file), buffer_(kChunk) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw InputError("no such file", Location(file.string()));
  }
  fileBytes_ = std::filesystem::file_size(file, ec);
  gz_ = gzopen(file.c_str(), "rb");
  if (gz_ == nullptr) {
    throw SystemError(std::string("cannot open the file: ") + std::strerror(errno),
                      Location(file.string()));
  }
  gzbuffer(gz_, 1 << 18);
}

LineReader::~LineReader() {
  if (gz_ != nullptr) {
    gzclose(gz_);
  }
}

std::uint64_t LineReader::bytesRead() const {
  const auto offset = gzoffset(gz_);
  return offset < 0 ? 0 : static_cast<std::uint64_t>(offset);
}

bool LineReader::fill() {
  if (eof_) {
    return false;
  }
  const int n = gzread(gz_, buffer_.data(), static_cast<unsigned>(buffer_.size()));
  if (n < 0) {
    int code = 0;
    const char* message = gzerror(gz_, &code);
    throw InputError(std::string("cannot read compressed data: ") + message,
                     Location(file_.string(), lineNumber_ + 1));
  }
  if (n == 0) {
    // A truncated .gz reads as a short file; zlib only says so through gzerror.
    int code = 0;
    const char* message = gzerror(gz_, &code);
    if (code != Z_OK && code != Z_STREAM_END) {
      throw InputError(std::string("cannot read compressed data: ") + message,
                       Location(file_.string(), lineNumber_ + 1));
    }
    eof_ = true;
    return false;
  }
  begin_ = 0;
  end_ = static_cast<std::size_t>(n);
  return true;
}

bool LineReader::next(std::string_view& line) {
  carry_.clear();
  bool carrying = false;
  for (;;) {
    if (begin_ == end_ && !fill()) {
      if (!carrying) {
        return false;
      }
      break;  // the last line has no '\n'
    }
    const char* start = buffer_.data() + begin_;
    const auto* newline = static_cast<const char*>(std::memchr(start, '\n', end_ - begin_));
    if (newline == nullptr) {
      carry_.append(start, end_ - begin_);
      carrying = true;
      begin_ = end_;
      continue;
    }
    const auto length = static_cast<std::size_t>(newline - start);
    begin_ += length + 1;
    if (carrying) {
      carry_.append(start, length);
      line = carry_;
    } else {
      line = std::string_view(start, length);
    }
    break;
  }
  if (carrying && line.data() != carry_.data()) {
    line = carry_;
  }
  if (!line.empty() && line.back() == '\r') {
    line.remove_suffix(1);
  }
  ++lineNumber_;
  return true;
}

}  // namespace knowteam::commonsense
