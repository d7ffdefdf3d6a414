#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace knowteam::commonsense {

// Concept id -> URI for the queries of an open store, at most `capacity` ids: an open-addressing
// table of (id, where the URI is) whose URIs live in one text buffer, so a look-up touches one
// slot and one URI instead of a bucket, a list node and a separately allocated string (the
// node-based std::unordered_map it replaces cost a page of Rel(c,_) about 5 % in cache misses).
class ConceptUriMemory {
 public:
  explicit ConceptUriMemory(std::size_t capacity) : capacity_(capacity) {}

  // Writes the URI of `id` (> 0) into `out`; false when it is not remembered.
  bool find(std::int64_t id, std::string& out) const {
    if (slots_.empty()) {
      return false;
    }
    for (std::size_t i = slot(id);; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.id == 0) {
        return false;
      }
      if (s.id == id) {
        out.assign(text_, s.offset, s.length);
        return true;
      }
    }
  }

  // Remembers the URI of `id` (> 0, not remembered yet), unless the memory is full.
  void remember(std::int64_t id, std::string_view uri) {
    if (count_ >= capacity_ || text_.size() + uri.size() > kMaxText) {
      return;
    }
    if ((count_ + 1) * 2 > slots_.size()) {
      grow();
    }
    place(
        Slot{id, static_cast<std::uint32_t>(text_.size()), static_cast<std::uint32_t>(uri.size())});
    text_.append(uri);
    ++count_;
  }

  void clear() {
    slots_.clear();
    text_.clear();
    count_ = 0;
    mask_ = 0;
  }

  std::size_t size() const { return count_; }

 private:
  struct Slot {
    std::int64_t id = 0;  // 0: free
    std::uint32_t offset = 0;
    std::uint32_t length = 0;
  };

  std::size_t slot(std::int64_t id) const {
    // Ids are dense: a multiplicative hash spreads neighbours over the table.
    return static_cast<std::size_t>((static_cast<std::uint64_t>(id) * 0x9e3779b97f4a7c15ULL) >>
                                    shift_) &
           mask_;
  }

  void place(const Slot& s) {
    std::size_t i = slot(s.id);
    while (slots_[i].id != 0) {
      i = (i + 1) & mask_;
    }
    slots_[i] = s;
  }

  void grow() {
    std::vector<Slot> old = std::move(slots_);
    const std::size_t size = old.empty() ? 1024 : old.size() * 2;
    slots_.assign(size, Slot{});
    mask_ = size - 1;
    shift_ = 64;
    for (std::size_t n = size; n > 1; n >>= 1) {
      --shift_;
    }
    for (const auto& s : old) {
      if (s.id != 0) {
        place(s);
      }
    }
  }

  static constexpr std::size_t kMaxText = 0xffffffffu;

  std::size_t capacity_;
  std::vector<Slot> slots_;
  std::string text_;
  std::size_t count_ = 0;
  std::size_t mask_ = 0;
  unsigned shift_ = 64;
};

}  // namespace knowteam::commonsense
