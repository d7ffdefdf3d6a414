#pragma once

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace knowteam {

enum class LogLevel { Trace, Debug, Info, Warn, Error, Off };

std::string_view toString(LogLevel level);
// "trace", "debug", "info", "warn", "error", "off"; nullopt otherwise.
std::optional<LogLevel> parseLogLevel(std::string_view text);

struct LogRecord {
  std::chrono::system_clock::time_point wallTime;
  LogLevel level;
  std::string name;  // "leonardo/kb"
  std::string message;
};

// Where records go. A sink serialises its own writes; loggers of many agents may share one.
class LogSink {
 public:
  virtual ~LogSink() = default;
  virtual void write(const LogRecord& record) = 0;
};

// "2026-12-12 16:30:00.123 info  leonardo/kb: message" to a FILE* (stderr by default).
class StreamSink final : public LogSink {
 public:
  explicit StreamSink(std::FILE* stream = stderr) : stream_(stream) {}
  void write(const LogRecord& record) override;

 private:
  std::mutex mutex_;
  std::FILE* stream_;
};

// Keeps records in memory; tests read them back.
class MemorySink final : public LogSink {
 public:
  void write(const LogRecord& record) override;
  std::vector<LogRecord> records() const;
  // Number of records whose message contains `text`.
  std::size_t count(std::string_view text) const;

 private:
  mutable std::mutex mutex_;
  std::vector<LogRecord> records_;
};

// A named, levelled handle on a sink. Cheap to copy; no global state, so each agent in a process
// has its own loggers: Logger("leonardo", sink).child("kb") logs as "leonardo/kb".
class Logger {
 public:
  // Discards everything.
  Logger() = default;
  Logger(std::string name, std::shared_ptr<LogSink> sink, LogLevel level = LogLevel::Info)
      : name_(std::move(name)), sink_(std::move(sink)), level_(level) {}

  Logger child(std::string_view component) const;
  const std::string& name() const { return name_; }
  LogLevel level() const { return level_; }
  void setLevel(LogLevel level) { level_ = level; }
  bool enabled(LogLevel level) const { return sink_ && level >= level_ && level != LogLevel::Off; }

  void log(LogLevel level, std::string message) const;

  template <typename... Args>
  void trace(fmt::format_string<Args...> f, Args&&... args) const {
    logf(LogLevel::Trace, f, std::forward<Args>(args)...);
  }
  template <typename... Args>
  void debug(fmt::format_string<Args...> f, Args&&... args) const {
    logf(LogLevel::Debug, f, std::forward<Args>(args)...);
  }
  template <typename... Args>
  void info(fmt::format_string<Args...> f, Args&&... args) const {
    logf(LogLevel::Info, f, std::forward<Args>(args)...);
  }
  template <typename... Args>
  void warn(fmt::format_string<Args...> f, Args&&... args) const {
    logf(LogLevel::Warn, f, std::forward<Args>(args)...);
  }
  template <typename... Args>
  void error(fmt::format_string<Args...> f, Args&&... args) const {
    logf(LogLevel::Error, f, std::forward<Args>(args)...);
  }

 private:
  template <typename... Args>
  void logf(LogLevel level, fmt::format_string<Args...> f, Args&&... args) const {
    if (enabled(level)) {
      log(level, fmt::format(f, std::forward<Args>(args)...));
    }
  }

  std::string name_;
  std::shared_ptr<LogSink> sink_;
  LogLevel level_ = LogLevel::Info;
};

}  // namespace knowteam
