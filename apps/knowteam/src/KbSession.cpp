#include "KbSession.hpp"

#include <algorithm>
#include <fstream>
#include <ostream>
#include <sstream>

#include "TextFile.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::cli {

namespace {

// Splits at blanks outside parentheses and quotes, so "external -p(a, b) true" has three words.
std::vector<std::string> words(std::string_view text) {
  std::vector<std::string> out;
  std::string current;
  int depth = 0;
  bool quoted = false;
  for (char c : text) {
    if (c == '"') {
      quoted = !quoted;
    } else if (!quoted && c == '(') {
      ++depth;
    } else if (!quoted && c == ')') {
      --depth;
    }
    if (!quoted && depth == 0 && (c == ' ' || c == '\t')) {
      if (!current.empty()) {
        out.push_back(std::move(current));
        current.clear();
      }
    } else {
      current += c;
    }
  }
  if (!current.empty()) {
    out.push_back(std::move(current));
  }
  return out;
}

std::string trim(std::string_view s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string_view::npos) {
    return {};
  }
  const auto end = s.find_last_not_of(" \t\r");
  return std::string(s.substr(begin, end - begin + 1));
}

Clingo::Symbol symbol(const std::string& text, const char* what) {
  try {
    return Clingo::parse_term(text.c_str());
  } catch (const std::exception& e) {
    throw InputError(std::string(what) + " '" + text + "' is not a ground term");
  }
}

// "robot(leonardo)" -> ("robot", [leonardo]); "base" -> ("base", []).
std::pair<std::string, std::vector<Clingo::Symbol>> sectionCall(const std::string& text) {
  const auto s = symbol(text, "section");
  if (s.type() != Clingo::SymbolType::Function || !s.is_positive() || s.name()[0] == '\0') {
    throw InputError("'" + text + "' is not a section such as base or robot(leonardo)");
  }
  const auto args = s.arguments();
  return {s.name(), std::vector<Clingo::Symbol>(args.begin(), args.end())};
}

std::uint64_t number(const std::string& text, const char* what) {
  if (text.empty() || !std::all_of(text.begin(), text.end(), ::isdigit)) {
    throw InputError(std::string(what) + " must be a number, not '" + text + "'");
  }
  return std::stoull(text);
}

std::string joinSymbols(const std::vector<Clingo::Symbol>& symbols) {
  std::vector<std::string> atoms;
  for (auto s : symbols) {
    atoms.push_back(s.to_string());
  }
  std::sort(atoms.begin(), atoms.end());
  std::string line;
  for (const auto& a : atoms) {
    line += (line.empty() ? "" : " ") + a;
  }
  return line;
}

void needWords(const std::vector<std::string>& w, std::size_t n, const char* usage) {
  if (w.size() < n) {
    throw InputError(std::string("usage: ") + usage);
  }
}

}  // namespace

std::vector<std::string> answerSetLines(const kb::SolveResult& result) {
  std::vector<std::string> lines;
  for (const auto& model : result.models) {
    lines.push_back(joinSymbols(model.symbols));
  }
  std::sort(lines.begin(), lines.end());
  return lines;
}

void printAnswerSets(std::ostream& out, const kb::SolveResult& result) {
  if (result.models.empty()) {
    out << "UNSATISFIABLE\n";
    return;
  }
  for (const auto& line : answerSetLines(result)) {
    out << line << "\n";
  }
}

std::string KbSession::help() {
  return R"(Commands (one a line; `CMD ... <<END` takes the following lines up to END as its text):
  add SECTION[(p,...)] RULES     add rules to a section, e.g. add robot(n) robot(n).
  load SECTION[(p,...)] FILE     add the rules of a file
  ground SECTION[(a,...)]...     ground sections in one step, e.g. ground robot(leonardo) base
  external ATOM true|false|free  set an external's truth value
  release ATOM                   release an external (permanently false)
  solve [N]                      solve (N models, default all) and print the answer sets
  models                         print the answer sets of the last solve again
  filter TEMPLATE...             matches per answer set, e.g. filter assign(wildcard,sr1)
  truth LITERAL                  true, false or unknown over the last solve's answer sets
  extend [TEMPLATE...] <<END     add an extension query; prints its id
  answer ID                      an extension query's results per answer set
  program ID                     an extension query's rewritten program
  query ID on|off                turn an extension query on or off
  register TEMPLATE... [--solves N]  register a filter query; changes are printed after solves
  unregister ID                  remove a filter or extension query (releases its section)
  queries                        the registered queries, with what registered them
  config KEY VALUE               set a clingo configuration entry, e.g. config configuration handy
  stats                          statistics of the knowledge base
  compact                        rebuild clingo from what is live, freeing released sections
  journal save FILE | load FILE  write what is live as a journal / replay a journal
  help, quit
)";
}

KbSession::Status KbSession::feed(const std::string& rawLine) {
  const std::string line = trim(rawLine);
  if (!pending_.empty()) {
    if (line == terminator_) {
      const auto command = std::move(pending_);
      const auto text = std::move(text_);
      pending_.clear();
      text_.clear();
      execute(command, text);
    } else {
      text_ += rawLine + "\n";
    }
    return pending_.empty() ? Status::Ready : Status::NeedMore;
  }
  if (line.empty() || line[0] == '#' || line[0] == '%') {
    return Status::Ready;
  }
  if (line == "quit" || line == "exit") {
    return Status::Quit;
  }
  const auto heredoc = line.rfind("<<");
  if (heredoc != std::string::npos && line.find_first_of(" \t", heredoc) == std::string::npos &&
      heredoc + 2 < line.size()) {
    pending_ = trim(line.substr(0, heredoc));
    terminator_ = line.substr(heredoc + 2);
    if (pending_.empty()) {
      pending_.clear();
      throw InputError("'<<" + terminator_ + "' needs a command before it");
    }
    return Status::NeedMore;
  }
  execute(line, {});
  return Status::Ready;
}

void KbSession::run(const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  auto status = Status::Ready;
  while (std::getline(lines, line)) {
    status = feed(line);
  }
  if (status == Status::NeedMore) {
    pending_.clear();
    text_.clear();
    throw InputError("the command's text has no end line (CMD <<END ... END)");
  }
}

void KbSession::execute(const std::string& command, const std::string& text) {
  const auto w = words(command);
  const auto& name = w.at(0);
  KbSessionObserver none;
  KbSessionObserver& observer = observer_ != nullptr ? *observer_ : none;
  if ((name == "load" || name == "journal") && !observer.filesAllowed()) {
    throw InputError("'" + name +
                     "' names files, which this console cannot reach; send the rules with add");
  }
  // The rest of the line after the command's first `skip` words: inline rules or templates.
  const auto rest = [&](std::size_t skip) {
    std::size_t pos = 0;
    for (std::size_t i = 0; i < skip && pos != std::string::npos; ++i) {
      pos = command.find(w[i], pos);
      pos = pos == std::string::npos ? pos : pos + w[i].size();
    }
    return pos == std::string::npos ? std::string() : trim(command.substr(pos));
  };
  if (name == "add" || name == "load") {
    needWords(w, 2, "add SECTION[(params)] RULES  |  load SECTION[(params)] FILE");
    const auto [section, params] = sectionCall(w[1]);
    std::vector<std::string> names;
    for (auto p : params) {
      names.push_back(p.to_string());
    }
    if (name == "load") {
      needWords(w, 3, "load SECTION[(params)] FILE");
      const auto path = std::filesystem::path(w[2]).is_relative() && !directory_.empty()
                            ? directory_ / w[2]
                            : std::filesystem::path(w[2]);
      kb_.add(section, names, observer.adding(section, names, readTextFile(path.string())), w[2]);
    } else {
      kb_.add(section, names, observer.adding(section, names, text.empty() ? rest(2) : text),
              "<" + section + ">");
    }
  } else if (name == "ground") {
    needWords(w, 2, "ground SECTION[(args)]...");
    std::vector<kb::ProgramPart> parts;
    for (std::size_t i = 1; i < w.size(); ++i) {
      auto [section, args] = sectionCall(w[i]);
      parts.push_back({std::move(section), std::move(args)});
    }
    kb_.ground(parts);
    observer.grounded(parts);
  } else if (name == "external") {
    needWords(w, 3, "external ATOM true|false|free");
    const auto atom = symbol(w[1], "atom");
    Clingo::TruthValue value = Clingo::TruthValue::Free;
    if (w[2] == "true") {
      value = Clingo::TruthValue::True;
    } else if (w[2] == "false") {
      value = Clingo::TruthValue::False;
    } else if (w[2] != "free") {
      throw InputError("truth value must be true, false or free, not '" + w[2] + "'");
    }
    kb_.assignExternal(atom, value);
    observer.assigned(atom, value);
  } else if (name == "release") {
    needWords(w, 2, "release ATOM");
    kb_.releaseExternal(symbol(w[1], "atom"));
    observer.irreversible(command);
  } else if (name == "solve") {
    solve(w);
  } else if (name == "models") {
    printAnswerSets(out_, kb_.snapshot()->result());
  } else if (name == "filter") {
    filter(rest(1));
  } else if (name == "truth") {
    needWords(w, 2, "truth LITERAL");
    out_ << kb::toString(kb_.truthValue(symbol(w[1], "literal"))) << "\n";
  } else if (name == "extend") {
    extend(w, text.empty() ? std::string() : text);
  } else if (name == "answer") {
    needWords(w, 2, "answer ID");
    const auto answer = kb_.extensionAnswer(number(w[1], "query id"));
    std::vector<std::string> lines;
    for (const auto& matches : answer.perModel) {
      lines.push_back(joinSymbols(matches));
    }
    std::sort(lines.begin(), lines.end());
    for (const auto& l : lines) {
      out_ << l << "\n";
    }
  } else if (name == "program") {
    needWords(w, 2, "program ID");
    out_ << kb_.extensionProgram(number(w[1], "query id"));
  } else if (name == "query") {
    needWords(w, 3, "query ID on|off");
    if (w[2] != "on" && w[2] != "off") {
      throw InputError("query ID on|off, not '" + w[2] + "'");
    }
    kb_.setQueryActive(number(w[1], "query id"), w[2] == "on");
    observer.queryActive(number(w[1], "query id"), w[2] == "on");
  } else if (name == "register") {
    needWords(w, 2, "register TEMPLATE... [--solves N]");
    kb::Lifetime lifetime;
    std::string templates = rest(1);
    const auto flag = templates.find("--solves");
    if (flag != std::string::npos) {
      lifetime = kb::Lifetime::forSolves(number(trim(templates.substr(flag + 8)), "--solves"));
      templates = trim(templates.substr(0, flag));
    }
    const auto id = kb_.registerFilter(kb::FilterQuery::parse(templates), lifetime,
                                       [this](const kb::QueryUpdate& u) { printUpdate(u); });
    queryOrigins_[id] = command;
    observer.queryAdded(id);
    out_ << "query " << id << "\n";
  } else if (name == "unregister") {
    needWords(w, 2, "unregister ID");
    kb_.unregister(number(w[1], "query id"));
    observer.irreversible(command);
  } else if (name == "queries") {
    for (const auto id : kb_.registeredQueries()) {
      const auto origin = queryOrigins_.find(id);
      std::string what =
          origin != queryOrigins_.end() ? origin->second : std::string("(not from here)");
      std::replace(what.begin(), what.end(), '\n', ' ');
      out_ << id << ": " << what << "\n";
    }
  } else if (name == "config") {
    needWords(w, 3, "config KEY VALUE");
    kb_.configure(w[1], w[2]);
    observer.irreversible(command);
  } else if (name == "stats") {
    out_ << kb_.statistics().toString();
  } else if (name == "compact") {
    kb_.compact();
    observer.irreversible(command);
  } else if (name == "journal") {
    needWords(w, 3, "journal save FILE | journal load FILE");
    if (w[1] == "save") {
      kb_.saveJournal(w[2]);
    } else if (w[1] == "load") {
      kb_.loadJournal(w[2]);
      observer.irreversible(command);
    } else {
      throw InputError("journal save FILE | journal load FILE, not '" + w[1] + "'");
    }
  } else if (name == "help") {
    out_ << help();
  } else {
    throw InputError("unknown command '" + name + "' (try help)");
  }
}

void KbSession::solve(const std::vector<std::string>& w) {
  kb::SolveOptions options;
  if (w.size() > 1) {
    options.models = number(w[1], "the number of models");
  }
  printAnswerSets(out_, kb_.solve(options));
}

void KbSession::filter(const std::string& templates) const {
  const auto answer = kb_.filter(kb::FilterQuery::parse(templates));
  if (answer.perModel.empty()) {
    out_ << "UNSATISFIABLE\n";
    return;
  }
  std::vector<std::string> lines;
  for (const auto& matches : answer.perModel) {
    lines.push_back(joinSymbols(matches));
  }
  std::sort(lines.begin(), lines.end());
  for (const auto& l : lines) {
    out_ << l << "\n";
  }
}

void KbSession::extend(const std::vector<std::string>& w, const std::string& rules) {
  if (rules.empty()) {
    throw InputError("usage: extend [TEMPLATE...] <<END, then the rules, then END");
  }
  std::string templates;
  for (std::size_t i = 1; i < w.size(); ++i) {
    templates += w[i] + " ";
  }
  const auto id = kb_.extend(
      rules, kb::FilterQuery::parse(templates), kb::Lifetime{},
      [this](const kb::QueryUpdate& u) { printUpdate(u); }, "<extend>");
  queryOrigins_[id] = "extend " + templates + "<< " + rules;
  if (observer_ != nullptr) {
    observer_->queryAdded(id);
  }
  out_ << "query " << id << "\n";
}

void KbSession::printUpdate(const kb::QueryUpdate& update) {
  out_ << "notify " << update.id;
  for (auto s : update.added) {
    out_ << " +" << s.to_string();
  }
  for (auto s : update.removed) {
    out_ << " -" << s.to_string();
  }
  out_ << (update.expired ? " (expired)" : "") << "\n";
}

}  // namespace knowteam::cli
