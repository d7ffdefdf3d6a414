#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace knowteam::commonsense {

// Concept URI -> id for an import into an empty store: an open-addressing table of (hash, id)
// whose keys live in one text buffer, so a look-up touches one slot and one key instead of a
// list node and a separately allocated string (the node-based std::unordered_map cost about a
// tenth of an import in hash-table walks and allocations).
class ConceptIds {
 public:
  // The id of `uri`, or 0 when it has none yet.
  std::int64_t find(std::string_view uri) const {
    if (slots_.empty()) {
      return 0;
    }
    const auto h = hash(uri);
    for (std::size_t i = h & mask_;; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.id == 0) {
        return 0;
      }
      if (s.hash == h && key(s) == uri) {
        return s.id;
      }
    }
  }

  // Gives `uri` the next id (1, 2, 3, ...); `uri` must not have one.
  std::int64_t add(std::string_view uri) {
    const std::int64_t id = static_cast<std::int64_t>(count_ + 1);
    put(uri, id);
    return id;
  }

  // Gives `key`, which has none, the value `id` (> 0) instead of the next id.
  void put(std::string_view key, std::int64_t id) {
    if ((count_ + 1) * 4 > slots_.size() * 3) {
      grow();
    }
    ++count_;
    Slot s{hash(key), static_cast<std::uint64_t>(text_.size()),
           static_cast<std::uint32_t>(key.size()), id};
    text_.append(key);
    place(s);
  }

  std::size_t size() const { return count_; }

 private:
  struct Slot {
    std::uint64_t hash = 0;
    std::uint64_t offset = 0;
    std::uint32_t length = 0;
    std::int64_t id = 0;  // 0: empty
  };

  static std::uint64_t hash(std::string_view s) {
    // FNV-1a over 8-byte words, then a final mix: URIs share long prefixes (/c/en/).
    std::uint64_t h = 0xcbf29ce484222325ULL ^ s.size();
    std::size_t i = 0;
    for (; i + 8 <= s.size(); i += 8) {
      std::uint64_t w = 0;
      for (std::size_t b = 0; b < 8; ++b) {
        w |= static_cast<std::uint64_t>(static_cast<unsigned char>(s[i + b])) << (8 * b);
      }
      h = (h ^ w) * 0x100000001b3ULL;
      h ^= h >> 29;
    }
    for (; i < s.size(); ++i) {
      h = (h ^ static_cast<unsigned char>(s[i])) * 0x100000001b3ULL;
    }
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdULL;
    h ^= h >> 33;
    return h;
  }

  std::string_view key(const Slot& s) const {
    return std::string_view(text_).substr(static_cast<std::size_t>(s.offset), s.length);
  }

  void place(const Slot& s) {
    for (std::size_t i = s.hash & mask_;; i = (i + 1) & mask_) {
      if (slots_[i].id == 0) {
        slots_[i] = s;
        return;
      }
    }
  }

  void grow() {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(old.empty() ? 1024 : old.size() * 2, Slot{});
    mask_ = slots_.size() - 1;
    for (const auto& s : old) {
      if (s.id != 0) {
        place(s);
      }
    }
  }

  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  std::size_t count_ = 0;
  std::string text_;
};

}  // namespace knowteam::commonsense
