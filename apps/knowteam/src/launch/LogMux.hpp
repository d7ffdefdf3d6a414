#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "OutputStream.hpp"

namespace knowteam::launch {

enum class ColorMode { automatic, always, never };

// "auto", "always", "never" (the --color values); InputError otherwise.
ColorMode parseColorMode(std::string_view text);
// Whether to colour what goes to `fd`: always, never, or (automatic) when it is a terminal,
// NO_COLOR is not set (no-color.org) and TERM is not "dumb".
bool colorWanted(ColorMode mode, int fd);

// The launcher's one log: the bytes its children write, cut into lines, each printed as
// "[name] line" (the prefix in the source's colour when colour is on) to the launcher's standard
// output or error, whichever the child wrote to; and the launcher's own lines, "[launch] ...".
// A line is written in one piece and flushed, so lines of different children never mix.
class LogMux {
 public:
  // A line longer than this is printed in pieces of this size (a child that never writes a
  // newline does not grow the launcher without bound).
  static constexpr std::size_t kMaxLine = 64 * 1024;

  LogMux(std::ostream& out, std::ostream& err, bool colorOut, bool colorErr);

  // A source's number for write() and flush(); colours go round in the order sources are added.
  std::size_t addSource(std::string name);
  // What a source wrote: its complete lines are printed, the rest waits for its newline.
  void write(std::size_t source, OutputStream stream, std::string_view bytes);
  // Prints what waits without a newline (the child closed the stream or ended).
  void flush(std::size_t source, OutputStream stream);
  // One line of the launcher's own, on standard output.
  void note(std::string_view line);

 private:
  struct Source {
    std::string name;
    std::string color;       // an ANSI SGR sequence
    std::string pending[2];  // per stream: bytes after the last newline
  };

  void print(const Source& source, OutputStream stream, std::string_view line);

  std::ostream* streams_[2];
  bool colored_[2];
  std::vector<Source> sources_;
};

}  // namespace knowteam::launch
