#include "knowteam/servicerobots/ObjectsFile.hpp"

#include <array>
#include <charconv>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include "knowteam/core/Error.hpp"

namespace knowteam::servicerobots {

namespace {

constexpr std::array<std::pair<ObjectType, const char*>, 5> kTypes{{
    {ObjectType::CupRed, "cup_red"},
    {ObjectType::CupBlue, "cup_blue"},
    {ObjectType::CupYellow, "cup_yellow"},
    {ObjectType::Door, "door"},
    {ObjectType::Human, "human"},
}};

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos)
    return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::optional<int> parseInt(std::string_view s) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size())
    return std::nullopt;
  return v;
}

// One object block being read.
struct Block {
  ObjectSpec spec;
  std::string name;
  bool haveType = false, haveX = false, haveY = false, haveOpen = false;
};

class Parser {
 public:
  explicit Parser(std::string fileName) : file_(std::move(fileName)) {}

  void line(std::string_view raw, std::size_t number) {
    line_ = number;
    const std::string_view text = trim(raw);
    if (text.empty() || text.front() == '#')
      return;
    if (text.front() == '[') {
      if (text.back() != ']')
        fail("a section header must end with ']'");
      section(trim(text.substr(1, text.size() - 2)));
      return;
    }
    const auto eq = text.find('=');
    if (eq == std::string_view::npos)
      fail("expected 'key = value', '[id]' or '[!id]'");
    if (!block_)
      fail("'key = value' outside an object block");
    value(trim(text.substr(0, eq)), trim(text.substr(eq + 1)));
  }

  std::vector<ObjectSpec> finish() {
    if (block_)
      fail("object block [" + block_->name + "] is not closed with [!" + block_->name + "]");
    if (inObjects_)
      fail("[Objects] is not closed with [!Objects]");
    if (!sawObjects_)
      fail("no [Objects] section");
    return std::move(objects_);
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(message, Location(file_, line_, 0, block_ ? "object " + block_->name : ""));
  }

  void section(std::string_view name) {
    const bool closing = !name.empty() && name.front() == '!';
    if (closing)
      name.remove_prefix(1);
    if (name == "Objects") {
      if (closing) {
        if (!inObjects_)
          fail("[!Objects] without [Objects]");
        if (block_)
          fail("[!Objects] inside object block [" + block_->name + "]");
        inObjects_ = false;
      } else {
        if (sawObjects_)
          fail("a second [Objects] section");
        inObjects_ = sawObjects_ = true;
      }
      return;
    }
    if (!inObjects_)
      fail("object block [" + std::string(name) + "] outside [Objects]");
    if (closing) {
      if (!block_ || block_->name != name)
        fail("[!" + std::string(name) + "] closes no open block" +
             (block_ ? " (open: [" + block_->name + "])" : ""));
      close();
      return;
    }
    if (block_)
      fail("object block [" + std::string(name) + "] starts inside [" + block_->name + "]");
    const auto id = parseInt(name);
    if (!id)
      fail("object id '" + std::string(name) + "' is not an integer");
    Block b;
    b.name = std::string(name);
    b.spec.id = *id;
    b.spec.line = line_;
    block_ = std::move(b);
    if (!ids_.insert(*id).second)
      fail("object id " + block_->name + " is used twice");
  }

  void value(std::string_view key, std::string_view value) {
    Block& b = *block_;
    auto integer = [&]() {
      const auto v = parseInt(value);
      if (!v)
        fail(std::string(key) + " = '" + std::string(value) + "' is not an integer");
      return *v;
    };
    const bool repeated = (key == "type" && b.haveType) || (key == "x" && b.haveX) ||
                          (key == "y" && b.haveY) || (key == "open" && b.haveOpen);
    if (repeated)
      fail("'" + std::string(key) + "' is given twice");
    if (key == "type") {
      bool known = false;
      for (const auto& [t, n] : kTypes)
        if (value == n) {
          b.spec.type = t;
          known = true;
        }
      if (!known)
        fail("unknown type '" + std::string(value) +
             "' (cup_red, cup_blue, cup_yellow, door, human)");
      b.haveType = true;
    } else if (key == "x") {
      b.spec.cell.x = integer();
      b.haveX = true;
    } else if (key == "y") {
      b.spec.cell.y = integer();
      b.haveY = true;
    } else if (key == "open") {
      if (value != "true" && value != "false")
        fail("open = '" + std::string(value) + "' is neither true nor false");
      b.spec.open = value == "true";
      b.haveOpen = true;
    } else {
      fail("unknown key '" + std::string(key) + "' (type, x, y, open)");
    }
  }

  void close() {
    const Block& b = *block_;
    if (!b.haveType)
      fail("object " + b.name + " has no type");
    if (!b.haveX || !b.haveY)
      fail("object " + b.name + " needs both x and y");
    if (b.haveOpen && b.spec.type != ObjectType::Door)
      fail("only doors have 'open'");
    objects_.push_back(b.spec);
    block_.reset();
  }

  std::string file_;
  std::size_t line_ = 0;
  bool inObjects_ = false, sawObjects_ = false;
  std::optional<Block> block_;
  std::set<int> ids_;
  std::vector<ObjectSpec> objects_;
};

}  // namespace

const char* toString(CupColour colour) {
  switch (colour) {
    case CupColour::Blue:
      return "blue";
    case CupColour::Red:
      return "red";
    case CupColour::Yellow:
      return "yellow";
  }
  return "?";
}

std::optional<CupColour> parseCupColour(std::string_view text) {
  for (CupColour c : {CupColour::Blue, CupColour::Red, CupColour::Yellow})
    if (text == toString(c))
      return c;
  return std::nullopt;
}

const char* toString(ObjectType type) {
  for (const auto& [t, n] : kTypes)
    if (t == type)
      return n;
  return "?";
}

std::optional<CupColour> cupColour(ObjectType type) {
  switch (type) {
    case ObjectType::CupRed:
      return CupColour::Red;
    case ObjectType::CupBlue:
      return CupColour::Blue;
    case ObjectType::CupYellow:
      return CupColour::Yellow;
    default:
      return std::nullopt;
  }
}

std::vector<ObjectSpec> parseObjects(std::string_view text, const std::string& fileName) {
  Parser parser(fileName);
  std::size_t number = 0;
  while (!text.empty()) {
    const auto nl = text.find('\n');
    parser.line(text.substr(0, nl), ++number);
    text.remove_prefix(nl == std::string_view::npos ? text.size() : nl + 1);
  }
  return parser.finish();
}

std::vector<ObjectSpec> loadObjects(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError("cannot read the file", Location(file.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return parseObjects(text.str(), file.string());
}

}  // namespace knowteam::servicerobots
