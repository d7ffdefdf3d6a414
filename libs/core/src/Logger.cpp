#include "knowteam/core/Logger.hpp"

#include <ctime>

namespace knowteam {

std::string_view toString(LogLevel level) {
  switch (level) {
    case LogLevel::Trace:
      return "trace";
    case LogLevel::Debug:
      return "debug";
    case LogLevel::Info:
      return "info";
    case LogLevel::Warn:
      return "warn";
    case LogLevel::Error:
      return "error";
    case LogLevel::Off:
      return "off";
  }
  return "?";
}

std::optional<LogLevel> parseLogLevel(std::string_view text) {
  for (auto level : {LogLevel::Trace, LogLevel::Debug, LogLevel::Info, LogLevel::Warn,
                     LogLevel::Error, LogLevel::Off}) {
    if (text == toString(level)) {
      return level;
    }
  }
  return std::nullopt;
}

void StreamSink::write(const LogRecord& record) {
  const auto t = std::chrono::system_clock::to_time_t(record.wallTime);
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(record.wallTime.time_since_epoch()) %
      1000;
  std::tm tm{};
  localtime_r(&t, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M:%S", &tm);
  std::lock_guard lock(mutex_);
  fmt::print(stream_, "{}.{:03d} {:<5} {}: {}\n", stamp, static_cast<int>(ms.count()),
             toString(record.level), record.name, record.message);
  std::fflush(stream_);
}

void MemorySink::write(const LogRecord& record) {
  std::lock_guard lock(mutex_);
  records_.push_back(record);
}

std::vector<LogRecord> MemorySink::records() const {
  std::lock_guard lock(mutex_);
  return records_;
}

std::size_t MemorySink::count(std::string_view text) const {
  std::lock_guard lock(mutex_);
  std::size_t n = 0;
  for (const auto& r : records_) {
    n += r.message.find(text) != std::string::npos ? 1 : 0;
  }
  return n;
}

Logger Logger::child(std::string_view component) const {
  std::string name = name_.empty() ? std::string(component) : name_ + "/" + std::string(component);
  return Logger(std::move(name), sink_, level_);
}

void Logger::log(LogLevel level, std::string message) const {
  if (enabled(level)) {
    sink_->write(LogRecord{std::chrono::system_clock::now(), level, name_, std::move(message)});
  }
}

}  // namespace knowteam
