#include "LogMux.hpp"

#include <cstdlib>
#include <cstring>
#include <unistd.h>

#include "knowteam/core/Error.hpp"

namespace knowteam::launch {

namespace {

// Not red: a red prefix reads as an error.
constexpr const char* kPalette[] = {"\x1b[36m", "\x1b[32m", "\x1b[33m", "\x1b[35m", "\x1b[34m",
                                    "\x1b[96m", "\x1b[92m", "\x1b[93m", "\x1b[95m", "\x1b[94m"};
constexpr const char* kLaunchColor = "\x1b[1m";
constexpr const char* kReset = "\x1b[0m";

std::size_t indexOf(OutputStream stream) {
  return stream == OutputStream::out ? 0 : 1;
}

std::string prefix(const std::string& name, const std::string& color, bool colored) {
  if (!colored) {
    return "[" + name + "] ";
  }
  return color + "[" + name + "]" + kReset + " ";
}

}  // namespace

ColorMode parseColorMode(std::string_view text) {
  if (text == "auto") {
    return ColorMode::automatic;
  }
  if (text == "always") {
    return ColorMode::always;
  }
  if (text == "never") {
    return ColorMode::never;
  }
  throw InputError("--color must be auto, always or never, not '" + std::string(text) + "'");
}

bool colorWanted(ColorMode mode, int fd) {
  if (mode != ColorMode::automatic) {
    return mode == ColorMode::always;
  }
  const char* noColor = std::getenv("NO_COLOR");
  const char* term = std::getenv("TERM");
  const bool noColorSet = noColor != nullptr && noColor[0] != '\0';
  const bool dumb = term != nullptr && std::strcmp(term, "dumb") == 0;
  return ::isatty(fd) == 1 && !noColorSet && !dumb;
}

LogMux::LogMux(std::ostream& out, std::ostream& err, bool colorOut, bool colorErr)
    : streams_{&out, &err}, colored_{colorOut, colorErr} {}

std::size_t LogMux::addSource(std::string name) {
  const std::size_t n = sources_.size();
  sources_.push_back(Source{std::move(name), kPalette[n % std::size(kPalette)], {}});
  return n;
}

void LogMux::write(std::size_t source, OutputStream stream, std::string_view bytes) {
  Source& s = sources_.at(source);
  std::string& pending = s.pending[indexOf(stream)];
  for (auto newline = bytes.find('\n'); newline != std::string_view::npos;
       newline = bytes.find('\n')) {
    pending.append(bytes.substr(0, newline));
    bytes.remove_prefix(newline + 1);
    if (!pending.empty() && pending.back() == '\r') {
      pending.pop_back();
    }
    print(s, stream, pending);
    pending.clear();
  }
  pending.append(bytes);
  while (pending.size() >= kMaxLine) {
    print(s, stream, std::string_view(pending).substr(0, kMaxLine));
    pending.erase(0, kMaxLine);
  }
}

void LogMux::flush(std::size_t source, OutputStream stream) {
  Source& s = sources_.at(source);
  std::string& pending = s.pending[indexOf(stream)];
  if (!pending.empty()) {
    print(s, stream, pending);
    pending.clear();
  }
}

void LogMux::note(std::string_view line) {
  std::string text = prefix("launch", kLaunchColor, colored_[0]);
  text.append(line);
  text.push_back('\n');
  *streams_[0] << text << std::flush;
}

void LogMux::print(const Source& source, OutputStream stream, std::string_view line) {
  const std::size_t i = indexOf(stream);
  std::string text = prefix(source.name, source.color, colored_[i]);
  text.append(line);
  text.push_back('\n');
  *streams_[i] << text << std::flush;
}

}  // namespace knowteam::launch
