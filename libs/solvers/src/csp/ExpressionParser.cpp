#include "knowteam/solvers/csp/ExpressionParser.hpp"

#include <cctype>
#include <charconv>
#include <cmath>

#include "knowteam/core/Error.hpp"

namespace knowteam::solvers::csp {

namespace {

// Recursive descent over the text; one instance per parse.
class Reader {
 public:
  Reader(std::string_view text, std::string_view origin, const ExpressionParser::Resolver& vars)
      : text_(text), origin_(origin), variables_(vars) {}

  Formula formula() {
    Formula f = disjunction();
    expectEnd();
    return f;
  }

  Term wholeTerm() {
    Term t = term();
    expectEnd();
    return t;
  }

 private:
  static constexpr int kMaxDepth = 200;  // nesting limit: hostile input must not exhaust the stack

  struct Depth {
    explicit Depth(Reader& r) : reader(r) {
      if (++reader.depth_ > kMaxDepth) {
        reader.fail("nesting deeper than " + std::to_string(kMaxDepth));
      }
    }
    ~Depth() { --reader.depth_; }
    Depth(const Depth&) = delete;
    Depth& operator=(const Depth&) = delete;
    Reader& reader;
  };

  Formula disjunction() {
    std::vector<Formula> parts{conjunction()};
    while (accept("||")) {
      parts.push_back(conjunction());
    }
    return Formula::any(std::move(parts));
  }

  Formula conjunction() {
    std::vector<Formula> parts{negation()};
    while (accept("&&")) {
      parts.push_back(negation());
    }
    return Formula::all(std::move(parts));
  }

  Formula negation() {
    Depth depth(*this);
    skipSpace();
    if (peek() == '!' && peekAt(1) != '=') {
      ++pos_;
      return !negation();
    }
    if (peek() == '(') {
      // "(" may open a formula or a term ("(x + 1) <= 2"): try the formula, fall back to a term.
      // If both fail, the error that got further into the text is the one that explains it.
      const std::size_t start = pos_;
      ++pos_;
      std::optional<InputError> formulaError;
      std::size_t formulaErrorAt = 0;
      try {
        Formula inner = disjunction();
        if (!accept(")")) {
          fail("expected ')'");
        }
        if (!comparisonAhead() && !arithmeticAhead()) {
          return inner;
        }
      } catch (const InputError& e) {
        formulaError = e;
        formulaErrorAt = failedAt_;
      }
      pos_ = start;
      try {
        return comparison();
      } catch (const InputError&) {
        if (formulaError && formulaErrorAt > failedAt_) {
          throw *formulaError;
        }
        throw;
      }
    }
    if (acceptWord("true")) {
      return Formula::truth(true);
    }
    if (acceptWord("false")) {
      return Formula::truth(false);
    }
    return comparison();
  }

  Formula comparison() {
    Term lhs = term();
    skipSpace();
    static constexpr std::pair<std::string_view, Comparison> kOps[] = {
        {"<=", Comparison::LessEqual}, {">=", Comparison::GreaterEqual},
        {"==", Comparison::Equal},     {"!=", Comparison::NotEqual},
        {"<", Comparison::Less},       {">", Comparison::Greater}};
    for (const auto& [symbol, op] : kOps) {
      if (accept(symbol)) {
        return Formula::compare(op, lhs, term());
      }
    }
    fail("expected a comparison (<, <=, >, >=, ==, !=)");
  }

  Term term() {
    Term t = product();
    for (;;) {
      skipSpace();
      if (accept("+")) {
        t = t + product();
      } else if (peek() == '-') {
        ++pos_;
        t = t - product();
      } else {
        return t;
      }
    }
  }

  Term product() {
    Term t = unary();
    for (;;) {
      if (accept("*")) {
        t = t * unary();
      } else if (accept("/")) {
        t = t / unary();
      } else {
        return t;
      }
    }
  }

  Term unary() {
    Depth depth(*this);
    if (accept("-")) {
      return -unary();
    }
    Term base = primary();
    if (accept("^")) {
      return pow(base, unary());
    }
    return base;
  }

  Term primary() {
    skipSpace();
    const char c = peek();
    if (c == '(') {
      ++pos_;
      Term t = term();
      expect(")");
      return t;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      return number();
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t start = pos_;
      std::string_view name = word();
      skipSpace();
      if (peek() == '(') {
        return call(name, start);
      }
      if (auto v = variables_(name)) {
        return *v;
      }
      pos_ = start;
      fail("unknown variable '" + std::string(name) + "'");
    }
    fail(atEnd() ? "unexpected end, expected a number, a variable or '('"
                 : "expected a number, a variable or '('");
  }

  Term call(std::string_view name, std::size_t start) {
    expect("(");
    std::vector<Term> args{term()};
    while (accept(",")) {
      args.push_back(term());
    }
    expect(")");
    using Unary = Term (*)(const Term&);
    using Binary = Term (*)(const Term&, const Term&);
    static const std::pair<std::string_view, Unary> kUnary[] = {
        {"sin", sin}, {"cos", cos}, {"exp", exp}, {"log", log}, {"sqrt", sqrt}, {"abs", abs}};
    static const std::pair<std::string_view, Binary> kBinary[] = {
        {"min", min}, {"max", max}, {"pow", pow}};
    for (const auto& [fn, f] : kUnary) {
      if (fn == name) {
        if (args.size() != 1) {
          pos_ = start;
          fail(std::string(name) + " takes 1 argument, got " + std::to_string(args.size()));
        }
        return f(args[0]);
      }
    }
    for (const auto& [fn, f] : kBinary) {
      if (fn == name) {
        if (args.size() != 2) {
          pos_ = start;
          fail(std::string(name) + " takes 2 arguments, got " + std::to_string(args.size()));
        }
        return f(args[0], args[1]);
      }
    }
    pos_ = start;
    fail("unknown function '" + std::string(name) + "'");
  }

  Term number() {
    const char* begin = text_.data() + pos_;
    const char* end = text_.data() + text_.size();
    double value = 0.0;
    auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec != std::errc{} || !std::isfinite(value)) {
      fail("malformed number");
    }
    pos_ += static_cast<std::size_t>(ptr - begin);
    return Term(value);
  }

  std::string_view word() {
    const std::size_t start = pos_;
    while (!atEnd() && (std::isalnum(static_cast<unsigned char>(peek())) || peek() == '_')) {
      ++pos_;
    }
    return text_.substr(start, pos_ - start);
  }

  bool comparisonAhead() {
    skipSpace();
    const char c = peek();
    return c == '<' || c == '>' || (c == '=' && peekAt(1) == '=') || (c == '!' && peekAt(1) == '=');
  }

  bool arithmeticAhead() {
    skipSpace();
    const char c = peek();
    return c == '+' || c == '-' || c == '*' || c == '/' || c == '^';
  }

  bool acceptWord(std::string_view w) {
    skipSpace();
    if (text_.substr(pos_, w.size()) != w) {
      return false;
    }
    const char next = peekAt(w.size());
    if (std::isalnum(static_cast<unsigned char>(next)) || next == '_') {
      return false;
    }
    pos_ += w.size();
    return true;
  }

  bool accept(std::string_view token) {
    skipSpace();
    if (text_.substr(pos_, token.size()) == token) {
      pos_ += token.size();
      return true;
    }
    return false;
  }

  void expect(std::string_view token) {
    if (!accept(token)) {
      fail("expected '" + std::string(token) + "'");
    }
  }

  void expectEnd() {
    skipSpace();
    if (!atEnd()) {
      fail("unexpected '" + std::string(1, peek()) + "'");
    }
  }

  void skipSpace() {
    while (!atEnd() && std::isspace(static_cast<unsigned char>(peek()))) {
      ++pos_;
    }
  }

  bool atEnd() const { return pos_ >= text_.size(); }
  char peek() const { return atEnd() ? '\0' : text_[pos_]; }
  char peekAt(std::size_t offset) const {
    return pos_ + offset < text_.size() ? text_[pos_ + offset] : '\0';
  }

  [[noreturn]] void fail(const std::string& message) {
    failedAt_ = pos_;
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < pos_ && i < text_.size(); ++i) {
      if (text_[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw InputError(message, Location(std::string(origin_), line, column));
  }

  std::string_view text_;
  std::string_view origin_;
  const ExpressionParser::Resolver& variables_;
  std::size_t pos_ = 0;
  std::size_t failedAt_ = 0;  // where the last error was raised
  int depth_ = 0;
};

}  // namespace

ExpressionParser::ExpressionParser(const std::map<std::string, Term, std::less<>>& variables)
    : variables_([variables](std::string_view name) -> std::optional<Term> {
        auto it = variables.find(name);
        return it == variables.end() ? std::nullopt : std::optional<Term>(it->second);
      }) {}

Formula ExpressionParser::parseFormula(std::string_view text, std::string_view origin) const {
  return Reader(text, origin, variables_).formula();
}

Term ExpressionParser::parseTerm(std::string_view text, std::string_view origin) const {
  return Reader(text, origin, variables_).wholeTerm();
}

}  // namespace knowteam::solvers::csp
