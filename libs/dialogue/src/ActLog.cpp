#include "knowteam/dialogue/ActLog.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <sodium.h>
#include <string>

#include "knowteam/core/Error.hpp"

namespace knowteam::dialogue {

namespace {

using nlohmann::json;

constexpr std::string_view kHeader = "knowteam-act-log 1";
// What a record adds to its payload: sequence number, checksum, separators, newline.
constexpr std::size_t kRecordOverhead = 32;

std::string base64(const std::vector<std::byte>& bytes) {
  std::string out(sodium_base64_ENCODED_LEN(bytes.size(), sodium_base64_VARIANT_ORIGINAL), '\0');
  sodium_bin2base64(out.data(), out.size(), reinterpret_cast<const unsigned char*>(bytes.data()),
                    bytes.size(), sodium_base64_VARIANT_ORIGINAL);
  out.resize(out.size() - 1);  // the terminating NUL
  return out;
}

std::vector<std::byte> fromBase64(const std::string& text) {
  std::vector<std::byte> out(text.size() / 4 * 3 + 3);
  std::size_t length = 0;
  if (sodium_base642bin(reinterpret_cast<unsigned char*>(out.data()), out.size(), text.data(),
                        text.size(), nullptr, &length, nullptr,
                        sodium_base64_VARIANT_ORIGINAL) != 0) {
    throw InputError("the reply is not base64");
  }
  out.resize(length);
  return out;
}

// Queries and console state requests change nothing: losing their record in a power cut costs
// only their being answered again, so they are written without waiting for the disk.
bool changesSomething(const SpeechAct& request) {
  if (const auto* console = std::get_if<ConsoleRequest>(&request.content)) {
    return console->op != ConsoleOp::State;
  }
  return request.performative != Performative::Query;
}

}  // namespace

ActLog::ActLog(std::filesystem::path path, Duration window, std::int64_t nowNs, bool sync,
               Logger log)
    : window_(window), log_(std::move(log)), latestNs_(nowNs) {
  if (path.empty()) {
    return;
  }
  const RecordFileContents contents = RecordFile::read(path, kHeader);
  load(path, contents);  // before the file is touched: a record it cannot read changes nothing
  if (contents.damage) {
    damage_ = contents.damage;
    log_.warn("act log damaged: {}", *contents.damage);
  }
  file_.emplace(std::move(path), kHeader, contents, sync);
  std::lock_guard lock(mutex_);
  forgetOldLocked(latestNs_);
}

void ActLog::load(const std::filesystem::path& path, const RecordFileContents& contents) {
  for (std::size_t i = 0; i < contents.payloads.size(); ++i) {
    try {
      const json j = json::parse(contents.payloads[i]);
      Entry entry{j.at("sealedNs").get<std::int64_t>(), j.at("recordedNs").get<std::int64_t>(),
                  fromBase64(j.at("reply").get<std::string>()),
                  contents.payloads[i].size() + kRecordOverhead};
      latestNs_ = std::max(latestNs_, entry.recordedNs);
      remember(Key{AgentId(j.at("sender").get<std::uint64_t>()), j.at("act").get<std::uint64_t>()},
               std::move(entry));
    } catch (const std::exception& e) {
      throw InputError(std::string("not an act-log record: ") + e.what(),
                       Location{path.string(), contents.lines[i]});
    }
  }
}

std::string ActLog::payloadOf(const Key& key, const Entry& entry) {
  return json{{"sender", key.first.value()},
              {"act", key.second},
              {"sealedNs", entry.sealedNs},
              {"recordedNs", entry.recordedNs},
              {"reply", base64(entry.reply)}}
      .dump();
}

void ActLog::remember(const Key& key, Entry entry) {
  if (const auto old = entries_.find(key); old != entries_.end()) {
    bySealedTime_.erase({old->second.sealedNs, key});
    liveBytes_ -= old->second.bytes;
    entries_.erase(old);
  }
  bySealedTime_.emplace(entry.sealedNs, key);
  liveBytes_ += entry.bytes;
  entries_.emplace(key, std::move(entry));
}

std::optional<SpeechAct> ActLog::replyTo(AgentId sender, std::uint64_t actId) const {
  std::lock_guard lock(mutex_);
  const auto it = entries_.find(Key{sender, actId});
  if (it == entries_.end()) {
    return std::nullopt;
  }
  return decode(it->second.reply);
}

void ActLog::record(AgentId sender, const SpeechAct& request, const SpeechAct& reply,
                    std::int64_t nowNs) {
  std::lock_guard lock(mutex_);
  const Key key{sender, request.id};
  if (entries_.contains(key)) {
    return;
  }
  Entry entry{request.timeNs, nowNs, encode(reply), 0};
  const std::string payload = payloadOf(key, entry);
  entry.bytes = payload.size() + kRecordOverhead;
  if (file_) {
    file_->append(payload, changesSomething(request));  // throws: nothing is remembered
  }
  remember(key, std::move(entry));
  latestNs_ = std::max(latestNs_, nowNs);
  compactIfMostlyForgotten();
}

void ActLog::forgetOld(std::int64_t nowNs) {
  std::lock_guard lock(mutex_);
  latestNs_ = std::max(latestNs_, nowNs);
  forgetOldLocked(latestNs_);
}

void ActLog::forgetOldLocked(std::int64_t nowNs) {
  const std::int64_t cutoff = nowNs - window_.count();
  while (!bySealedTime_.empty() && bySealedTime_.begin()->first < cutoff) {
    const auto it = entries_.find(bySealedTime_.begin()->second);
    liveBytes_ -= it->second.bytes;
    entries_.erase(it);
    bySealedTime_.erase(bySealedTime_.begin());
  }
  compactIfMostlyForgotten();
}

void ActLog::compactIfMostlyForgotten() {
  if (!file_ || file_->size() <= kCompactFromBytes || file_->size() <= 2 * liveBytes_ ||
      file_->size() < retryCompactionAt_) {
    return;
  }
  std::vector<std::string> payloads;
  payloads.reserve(entries_.size());
  for (const auto& [sealedNs, key] : bySealedTime_) {
    payloads.push_back(payloadOf(key, entries_.at(key)));
  }
  const auto before = file_->size();
  try {
    file_->rewrite(payloads, file_->nextSequence());
  } catch (const Error& e) {
    // The records are all still in the file, which is only larger than it needs to be.
    log_.error("cannot compact the act log: {}", e.what());
    retryCompactionAt_ = file_->size() + kCompactFromBytes;
    return;
  }
  log_.debug("act log compacted from {} to {} bytes ({} acts remembered)", before, file_->size(),
             entries_.size());
}

std::size_t ActLog::size() const {
  std::lock_guard lock(mutex_);
  return entries_.size();
}

std::int64_t ActLog::latestNs() const {
  std::lock_guard lock(mutex_);
  return latestNs_;
}

std::uintmax_t ActLog::fileBytes() const {
  std::lock_guard lock(mutex_);
  return file_ ? file_->size() : 0;
}

}  // namespace knowteam::dialogue
