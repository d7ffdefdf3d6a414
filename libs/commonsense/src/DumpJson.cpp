#include "DumpJson.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace knowteam::commonsense {

namespace {

constexpr int kMaxDepth = 64;

class Scanner {
 public:
  explicit Scanner(std::string_view text) : t_(text) {}

  void scan(Edge& edge, double& weight) {
    space();
    if (pos_ == t_.size() || t_[pos_] != '{') {
      value(0);  // throws when the text is not JSON at all
      end();
      throw std::invalid_argument("the json column is not a JSON object");
    }
    bool weightIsNumber = true;
    ++pos_;
    space();
    if (peek() == '}') {
      ++pos_;
    } else {
      for (;;) {
        space();
        if (peek() != '"') {
          fail("expected a key");
        }
        string(&key_);
        space();
        if (peek() != ':') {
          fail("expected ':'");
        }
        ++pos_;
        space();
        if (key_ == "weight") {
          weightIsNumber = peek() == '-' || (peek() >= '0' && peek() <= '9');
          if (weightIsNumber) {
            weight = number(true);
          } else {
            value(1);
          }
        } else if (key_ == "dataset") {
          stringOrSkip(edge.dataset);
        } else if (key_ == "license") {
          stringOrSkip(edge.license);
        } else if (key_ == "surfaceText") {
          stringOrSkip(edge.surfaceText);
        } else if (key_ == "surfaceStart") {
          stringOrSkip(edge.surfaceStart);
        } else if (key_ == "surfaceEnd") {
          stringOrSkip(edge.surfaceEnd);
        } else if (key_ == "sources") {
          const auto begin = pos_;
          value(1);
          edge.sources.assign(t_.substr(begin, pos_ - begin));
        } else {
          value(1);
        }
        space();
        const char c = peek();
        ++pos_;
        if (c == '}') {
          break;
        }
        if (c != ',') {
          --pos_;
          fail("expected ',' or '}'");
        }
      }
    }
    end();
    if (!weightIsNumber) {
      throw std::invalid_argument("weight is not a number");
    }
  }

 private:
  [[noreturn]] void fail(const char* what) const {
    throw std::invalid_argument(std::string("the json column is not JSON: ") + what + " at byte " +
                                std::to_string(pos_ + 1));
  }

  char peek() const { return pos_ < t_.size() ? t_[pos_] : '\0'; }

  void space() {
    while (pos_ < t_.size() &&
           (t_[pos_] == ' ' || t_[pos_] == '\t' || t_[pos_] == '\n' || t_[pos_] == '\r')) {
      ++pos_;
    }
  }

  void end() {
    space();
    if (pos_ != t_.size()) {
      fail("text after the JSON value");
    }
  }

  void stringOrSkip(std::string& out) {
    if (peek() == '"') {
      string(&out);
    } else {
      value(1);
      out.clear();  // not a string: as if absent
    }
  }

  unsigned byte(std::size_t at) const {
    return at < t_.size() ? static_cast<unsigned char>(t_[at]) : 0u;
  }

  // A UTF-8 sequence starting at pos_ (a byte >= 0x80); returns its length.
  std::size_t utf8() const {
    const unsigned b = byte(pos_);
    auto cont = [&](std::size_t i, unsigned lo = 0x80, unsigned hi = 0xBF) {
      const unsigned c = byte(pos_ + i);
      return c >= lo && c <= hi;
    };
    if (b >= 0xC2 && b <= 0xDF && cont(1)) {
      return 2;
    }
    if (b == 0xE0 && cont(1, 0xA0) && cont(2)) {
      return 3;
    }
    if (((b >= 0xE1 && b <= 0xEC) || b == 0xEE || b == 0xEF) && cont(1) && cont(2)) {
      return 3;
    }
    if (b == 0xED && cont(1, 0x80, 0x9F) && cont(2)) {
      return 3;
    }
    if (b == 0xF0 && cont(1, 0x90) && cont(2) && cont(3)) {
      return 4;
    }
    if (b >= 0xF1 && b <= 0xF3 && cont(1) && cont(2) && cont(3)) {
      return 4;
    }
    if (b == 0xF4 && cont(1, 0x80, 0x8F) && cont(2) && cont(3)) {
      return 4;
    }
    fail("invalid UTF-8 in a string");
  }

  unsigned hex4() {
    unsigned v = 0;
    for (int i = 0; i < 4; ++i, ++pos_) {
      const char c = peek();
      v <<= 4;
      if (c >= '0' && c <= '9') {
        v |= static_cast<unsigned>(c - '0');
      } else if (c >= 'a' && c <= 'f') {
        v |= static_cast<unsigned>(c - 'a' + 10);
      } else if (c >= 'A' && c <= 'F') {
        v |= static_cast<unsigned>(c - 'A' + 10);
      } else {
        fail("bad \\u escape");
      }
    }
    return v;
  }

  static void appendUtf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  // A string at pos_ (on its '"'); its unescaped text into *out when out is given.
  void string(std::string* out) {
    ++pos_;
    if (out != nullptr) {
      out->clear();
    }
    std::size_t run = pos_;  // start of the text not yet copied
    for (;;) {
      if (pos_ >= t_.size()) {
        fail("a string does not end");
      }
      const unsigned c = byte(pos_);
      if (c == '"') {
        break;
      }
      if (c < 0x20) {
        fail("a control character in a string");
      }
      if (c >= 0x80) {
        pos_ += utf8();
        continue;
      }
      if (c != '\\') {
        ++pos_;
        continue;
      }
      if (out != nullptr) {
        out->append(t_.substr(run, pos_ - run));
      }
      ++pos_;
      const char e = peek();
      ++pos_;
      char plain = 0;
      switch (e) {
        case '"':
          plain = '"';
          break;
        case '\\':
          plain = '\\';
          break;
        case '/':
          plain = '/';
          break;
        case 'b':
          plain = '\b';
          break;
        case 'f':
          plain = '\f';
          break;
        case 'n':
          plain = '\n';
          break;
        case 'r':
          plain = '\r';
          break;
        case 't':
          plain = '\t';
          break;
        case 'u': {
          unsigned cp = hex4();
          if (cp >= 0xDC00 && cp <= 0xDFFF) {
            fail("a lone low surrogate");
          }
          if (cp >= 0xD800 && cp <= 0xDBFF) {
            if (peek() != '\\' || byte(pos_ + 1) != 'u') {
              fail("a high surrogate without its low half");
            }
            pos_ += 2;
            const unsigned low = hex4();
            if (low < 0xDC00 || low > 0xDFFF) {
              fail("a high surrogate without its low half");
            }
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          }
          if (out != nullptr) {
            appendUtf8(*out, cp);
          }
          break;
        }
        default:
          --pos_;
          fail("bad escape in a string");
      }
      if (plain != 0 && out != nullptr) {
        *out += plain;
      }
      run = pos_;
    }
    if (out != nullptr) {
      out->append(t_.substr(run, pos_ - run));
    }
    ++pos_;
  }

  bool digit() const { return peek() >= '0' && peek() <= '9'; }

  double number(bool wanted) {
    const auto begin = pos_;
    if (peek() == '-') {
      ++pos_;
    }
    if (peek() == '0') {
      ++pos_;
    } else if (digit()) {
      while (digit()) {
        ++pos_;
      }
    } else {
      fail("bad number");
    }
    if (peek() == '.') {
      ++pos_;
      if (!digit()) {
        fail("bad number");
      }
      while (digit()) {
        ++pos_;
      }
    }
    if (peek() == 'e' || peek() == 'E') {
      ++pos_;
      if (peek() == '+' || peek() == '-') {
        ++pos_;
      }
      if (!digit()) {
        fail("bad number");
      }
      while (digit()) {
        ++pos_;
      }
    }
    if (!wanted) {
      return 0;
    }
    double v = 0;
    const auto* first = t_.data() + begin;
    const auto* last = t_.data() + pos_;
    const auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec == std::errc::result_out_of_range) {
      return std::strtod(std::string(first, last).c_str(), nullptr);  // +-HUGE_VAL or tiny
    }
    if (ec != std::errc() || ptr != last) {
      fail("bad number");
    }
    return v;
  }

  void literal(std::string_view word) {
    if (t_.substr(pos_, word.size()) != word) {
      fail("unexpected character");
    }
    pos_ += word.size();
  }

  void value(int depth) {
    if (depth > kMaxDepth) {
      fail("nested too deeply");
    }
    space();
    switch (peek()) {
      case '"':
        string(nullptr);
        return;
      case '{':
        ++pos_;
        space();
        if (peek() == '}') {
          ++pos_;
          return;
        }
        for (;;) {
          space();
          if (peek() != '"') {
            fail("expected a key");
          }
          string(nullptr);
          space();
          if (peek() != ':') {
            fail("expected ':'");
          }
          ++pos_;
          value(depth + 1);
          space();
          if (peek() == '}') {
            ++pos_;
            return;
          }
          if (peek() != ',') {
            fail("expected ',' or '}'");
          }
          ++pos_;
        }
      case '[':
        ++pos_;
        space();
        if (peek() == ']') {
          ++pos_;
          return;
        }
        for (;;) {
          value(depth + 1);
          space();
          if (peek() == ']') {
            ++pos_;
            return;
          }
          if (peek() != ',') {
            fail("expected ',' or ']'");
          }
          ++pos_;
        }
      case 't':
        literal("true");
        return;
      case 'f':
        literal("false");
        return;
      case 'n':
        literal("null");
        return;
      default:
        if (peek() == '-' || digit()) {
          number(false);
          return;
        }
        fail(pos_ >= t_.size() ? "the text ends where a value should be" : "unexpected character");
    }
  }

  std::string_view t_;
  std::size_t pos_ = 0;
  std::string key_;
};

}  // namespace

void scanDumpJson(std::string_view text, Edge& edge, double& weight) {
  Scanner(text).scan(edge, weight);
}

}  // namespace knowteam::commonsense
