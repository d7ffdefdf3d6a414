#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace knowteam {

// Where something went wrong, as precisely as the reporter knows it. Every part is optional.
struct Location {
  Location() = default;
  Location(std::string file_, std::size_t line_ = 0, std::size_t column_ = 0,
           std::string element_ = {})
      : file(std::move(file_)), line(line_), column(column_), element(std::move(element_)) {}
  static Location ofElement(std::string element_) {
    return Location({}, 0, 0, std::move(element_));
  }

  std::string file;        // path as the user gave it
  std::size_t line = 0;    // 1-based; 0: unknown
  std::size_t column = 0;  // 1-based; 0: unknown
  std::string element;     // e.g. an ALICA element id, a section name, an edge URI

  bool empty() const { return file.empty() && line == 0 && element.empty(); }
  // "file:line:column [element]", leaving out what is unknown.
  std::string toString() const;
};

// Base of every error KnowTeam reports at an API boundary. what() reads
// "<where>: <message>" so a person can act on it without a debugger.
class Error : public std::runtime_error {
 public:
  explicit Error(std::string message, Location where = {});
  const std::string& message() const { return message_; }
  const Location& where() const { return where_; }

 private:
  std::string message_;
  Location where_;
};

// Input that could not be read or understood: files, programs, messages, command-line values.
class InputError : public Error {
 public:
  using Error::Error;
};

// A request that is valid in form but not allowed now (unknown section, closed knowledge base).
class StateError : public Error {
 public:
  using Error::Error;
};

// The operating system refused: files, sockets, threads.
class SystemError : public Error {
 public:
  using Error::Error;
};

}  // namespace knowteam
