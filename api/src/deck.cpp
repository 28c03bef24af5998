// Reader of original MILSTOL input decks (docs/deck-format.md).
//
// Four layers, each small:
//   - the namelist variables each group may set (VariableSpec tables), kept in
//     one VariableStore so that values persist between group reads;
//   - a GroupLexer that turns the body of one group into tokens;
//   - a GroupParser that reads the assignments of one group into the store;
//   - a DeckReader that follows PROGRAM MILSTOL: MAIN, INSEQ, EXSEQ, and
//     records a DeckRun for every EXSEQ 5 (takeoff) and 6 (landing).
// The mapping of the store onto the core's types comes last.
#include "milstol/api/deck.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <utility>

namespace milstol::api {

DeckError::DeckError(int line, const std::string& message)
    : std::runtime_error("line " + std::to_string(line) + ": " + message), line_(line), message_(message) {}

namespace {

// ------------------------------------------------------------------ text

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
bool is_letter(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool is_name_char(char c) { return is_letter(c) || is_digit(c); }
bool is_word_char(char c) { return is_name_char(c) || c == '.' || c == '+' || c == '-'; }

std::string upper(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && is_blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_blank(text.back())) text.remove_suffix(1);
  return text;
}

// Columns first..last (1-based, inclusive) of a card, as far as it reaches.
std::string_view columns(std::string_view card, std::size_t first, std::size_t last) {
  if (card.size() < first) return {};
  return card.substr(first - 1, last - first + 1);
}

// The deck split into lines ("\n" or "\r\n"); a final newline ends the last
// line rather than starting an empty one.
class DeckLines {
 public:
  explicit DeckLines(std::string_view text) {
    while (!text.empty()) {
      const std::size_t end = text.find('\n');
      std::string_view line = text.substr(0, end);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      lines_.push_back(line);
      if (end == std::string_view::npos) break;
      text.remove_prefix(end + 1);
    }
  }

  std::size_t size() const { return lines_.size(); }
  std::string_view operator[](std::size_t index) const { return lines_[index]; }
  // The line to name when the deck ends too early: its last one.
  int last_number() const { return std::max<int>(1, static_cast<int>(lines_.size())); }

 private:
  std::vector<std::string_view> lines_;
};

int number_of(std::size_t line_index) { return static_cast<int>(line_index) + 1; }

bool is_comment_or_blank(std::string_view line) {
  const std::string_view text = trim(line);
  if (text.empty() || text.front() == '*' || text.front() == '!') return true;
  const bool fortran_comment = (line[0] == 'C' || line[0] == 'c') && (line.size() == 1 || is_blank(line[1]));
  return fortran_comment;
}

// "$NAME" or "&NAME" at the start of a line (after blanks): where the name is.
struct GroupStart {
  std::string name;        // upper case
  std::size_t end_column;  // just past the name
};

std::optional<GroupStart> group_start(std::string_view line) {
  std::size_t i = 0;
  while (i < line.size() && is_blank(line[i])) ++i;
  if (i + 1 >= line.size() || (line[i] != '$' && line[i] != '&') || !is_letter(line[i + 1])) return std::nullopt;
  const std::size_t first = ++i;
  while (i < line.size() && is_name_char(line[i])) ++i;
  return GroupStart{upper(line.substr(first, i - first)), i};
}

// ------------------------------------------------------------- variables

enum class ValueType { real, integer };

struct VariableSpec {
  std::string_view name;       // as written in the deck
  std::string_view stored_as;  // the variable it sets (TEMF sets TEMP)
  std::size_t capacity;        // how many values it holds; 1 for a scalar
  ValueType type;
  double min, max;             // the range of an integer
  bool in_common;              // one variable for every group that lists it
};

constexpr double any_integer = 1.0e9;

constexpr VariableSpec real(std::string_view name) {
  return {name, name, 1, ValueType::real, 0.0, 0.0, false};
}
constexpr VariableSpec reals(std::string_view name, std::size_t capacity = max_array_values) {
  return {name, name, capacity, ValueType::real, 0.0, 0.0, false};
}
constexpr VariableSpec integer(std::string_view name, double min, double max) {
  return {name, name, 1, ValueType::integer, min, max, false};
}
constexpr VariableSpec integers(std::string_view name, std::size_t capacity) {
  return {name, name, capacity, ValueType::integer, -any_integer, any_integer, false};
}
constexpr VariableSpec alias(std::string_view name, VariableSpec target) {
  target.name = name;
  return target;
}
constexpr VariableSpec common(VariableSpec variable) {
  variable.in_common = true;
  return variable;
}

constexpr double max_matrix = static_cast<double>(max_matrix_entries);
constexpr double max_count = static_cast<double>(max_array_values);

// The namelists of the listing (Tables 4-1, 4-3 to 4-6).
constexpr VariableSpec main_variables[] = {
    integer("NWT", 1, max_matrix),   reals("WTL", max_matrix_entries),
    integer("NHF", 1, max_matrix),   reals("HFL", max_matrix_entries),
    real("VWK"),                     integer("IATM", 0, 5),
    real("TEMP"),                    alias("TEMF", real("TEMP")),
    integers("INSEQ", max_sequence_entries), integers("EXSEQ", max_sequence_entries),
};
constexpr VariableSpec takeoff_variables[] = {
    real("VSC"),    common(real("DFLP")), real("RCOEF"), real("BCOEF"), real("VMCGK"), real("VMCAK"),
    real("ROTATN"), real("ROTPT"),           real("TIMR"),  real("TIMB"),  real("DGLO"),
};
constexpr VariableSpec landing_variables[] = {
    common(real("DFLP")), real("ROTPT"), real("HFOB"),  real("ROTATN"), real("VMCGK"), real("TBRK"),
    real("TSP"),             real("APR"),   real("RCOEF"), real("BCOEF"),  real("TREV"),  real("GAMMA"),
    real("RS"),              real("VMCAK"), real("DGTH"),  real("DGTD"),
};
constexpr VariableSpec aero_variables[] = {
    real("S"),     real("BW"),    integer("JFIG", 1, 3),     real("C4HT"),  real("GALMX"),
    real("ALPMX"), real("ACLMD"), real("FBP"),               real("WINCD"), integer("NX", 0, max_count),
    reals("XC"),   integer("NY", 0, max_count), reals("YC"), integer("NZ", 0, max_count),
    reals("ZC"),   reals("CLA"),  reals("CDA"),  real("DCLSP"), real("DCDSP"), real("EODCL"), real("EODCD"),
};
constexpr VariableSpec thrust_variables[] = {
    integer("N", 0, max_count), reals("VKS"),   reals("THST"),  reals("RDRG"), reals("TIDL"),
    reals("TSLT"),              reals("TREV"),  real("THID"),   real("ENGNO"), real("SCALE"),
    integer("NENG", 0, 2),      reals("DWME"),
};

struct GroupSpec {
  std::string_view name;
  std::span<const VariableSpec> variables;
};

constexpr GroupSpec main_group{"MAIN", main_variables};
constexpr GroupSpec takeoff_group{"TAKEOF1", takeoff_variables};
constexpr GroupSpec landing_group{"LAND1", landing_variables};
constexpr GroupSpec aero_group{"AERT1", aero_variables};
constexpr GroupSpec thrust_group{"THT1", thrust_variables};
constexpr const GroupSpec* all_groups[] = {&main_group, &takeoff_group, &landing_group, &aero_group, &thrust_group};

const GroupSpec* find_group(std::string_view name) {
  for (const GroupSpec* group : all_groups)
    if (group->name == name) return group;
  return nullptr;
}

const VariableSpec* find_variable(const GroupSpec& group, std::string_view name) {
  for (const VariableSpec& variable : group.variables)
    if (variable.name == name) return &variable;
  return nullptr;
}

std::string storage_key(const GroupSpec& group, const VariableSpec& variable) {
  const std::string_view owner = variable.in_common ? std::string_view("COMMON") : group.name;
  return std::string(owner) + "." + std::string(variable.stored_as);
}

// Every value the deck has set so far. An array is as long as the furthest
// element ever set; an element never set is zero, as in the listing.
class VariableStore {
 public:
  void set(const std::string& key, std::size_t first, const std::vector<double>& values) {
    std::vector<double>& stored = values_[key];
    if (stored.size() < first + values.size()) stored.resize(first + values.size(), 0.0);
    std::copy(values.begin(), values.end(), stored.begin() + static_cast<std::ptrdiff_t>(first));
  }

  bool given(const GroupSpec& group, std::string_view name) const { return !values(group, name).empty(); }
  std::size_t length(const GroupSpec& group, std::string_view name) const { return values(group, name).size(); }

  double real(const GroupSpec& group, std::string_view name, double fallback = 0.0) const {
    const std::vector<double>& v = values(group, name);
    return v.empty() ? fallback : v.front();
  }
  int integer(const GroupSpec& group, std::string_view name, int fallback = 0) const {
    return static_cast<int>(real(group, name, fallback));
  }

  // The first `count` values (read_deck has checked that there are as many).
  std::vector<double> first(const GroupSpec& group, std::string_view name, std::size_t count) const {
    std::vector<double> v = values(group, name);
    v.resize(count, 0.0);
    return v;
  }

  const std::vector<double>& values(const GroupSpec& group, std::string_view name) const {
    const VariableSpec* variable = find_variable(group, name);
    if (variable == nullptr) throw std::logic_error("deck reader: no variable " + std::string(name));
    const auto found = values_.find(storage_key(group, *variable));
    return found == values_.end() ? empty_ : found->second;
  }

 private:
  std::map<std::string, std::vector<double>> values_;
  std::vector<double> empty_;
};

// ----------------------------------------------------------------- lexer

enum class TokenKind { name, number, equals, comma, star, open, close, end_of_group, end_of_deck };

struct Token {
  TokenKind kind = TokenKind::end_of_deck;
  std::string text;  // names in upper case, numbers as written
  int line = 0;
};

std::string describe(const Token& token) {
  switch (token.kind) {
    case TokenKind::name:
    case TokenKind::number: return token.text;
    case TokenKind::end_of_group: return "the end of the namelist";
    case TokenKind::end_of_deck: return "the end of the deck";
    default: return "'" + token.text + "'";
  }
}

// The tokens of one group's body, from just after "$NAME" to its terminator
// ("$", "$END", "&END" or "/"), across lines. After the terminator the rest of
// its line must be blank; the group's reader then goes on at the next line.
class GroupLexer {
 public:
  GroupLexer(const DeckLines& lines, std::size_t line_index, std::size_t column, std::string_view group,
             int group_line)
      : lines_(lines), line_(line_index), column_(column), group_(group), group_line_(group_line) {}

  const Token& peek() {
    if (!ahead_) ahead_ = scan();
    return *ahead_;
  }

  Token take() {
    Token token = peek();
    ahead_.reset();
    return token;
  }

  // The line after the one that holds the terminator.
  std::size_t next_line_index() const { return line_ + 1; }

 private:
  std::string_view current() const { return lines_[line_]; }
  int line_number() const { return number_of(line_); }

  Token make(TokenKind kind, std::string text) const { return {kind, std::move(text), line_number()}; }

  // Moves to the next character that is not blank; false at the end of the deck.
  bool skip_blanks() {
    while (line_ < lines_.size()) {
      while (column_ < current().size() && is_blank(current()[column_])) ++column_;
      if (column_ < current().size()) return true;
      if (line_ + 1 == lines_.size()) return false;
      ++line_;
      column_ = 0;
    }
    return false;
  }

  Token scan() {
    if (!skip_blanks()) return make(TokenKind::end_of_deck, "");
    const char c = current()[column_];
    switch (c) {
      case '=': ++column_; return make(TokenKind::equals, "=");
      case ',': ++column_; return make(TokenKind::comma, ",");
      case '*': ++column_; return make(TokenKind::star, "*");
      case '(': ++column_; return make(TokenKind::open, "(");
      case ')': ++column_; return make(TokenKind::close, ")");
      case '/': ++column_; return terminator();
      case '$':
      case '&': return sigil();
      default: break;
    }
    if (is_word_char(c)) return word();
    throw DeckError(line_number(), "unexpected character '" + std::string(1, c) + "' in namelist " +
                                       std::string(group_));
  }

  // "$" or "$END" or "&END" ends the group; "$NAME" or "&NAME" starts another.
  Token sigil() {
    const char c = current()[column_];
    std::size_t end = column_ + 1;
    if (end < current().size() && is_letter(current()[end]))
      while (end < current().size() && is_name_char(current()[end])) ++end;
    const std::string name = upper(current().substr(column_ + 1, end - column_ - 1));
    if (name == "END" || (c == '$' && name.empty())) {
      column_ = end;
      return terminator();
    }
    if (name.empty())
      throw DeckError(line_number(), "unexpected character '&' in namelist " + std::string(group_));
    throw DeckError(line_number(), "namelist " + std::string(group_) + " from line " + std::to_string(group_line_) +
                                       " is not terminated before " + std::string(1, c) + name);
  }

  Token terminator() {
    if (!trim(current().substr(column_)).empty())
      throw DeckError(line_number(), "text after the end of namelist " + std::string(group_));
    column_ = current().size();
    return make(TokenKind::end_of_group, "$");
  }

  Token word() {
    const std::size_t start = column_;
    while (column_ < current().size() && is_word_char(current()[column_])) ++column_;
    const std::string_view text = current().substr(start, column_ - start);
    if (!is_letter(text.front())) return make(TokenKind::number, std::string(text));
    if (!std::all_of(text.begin(), text.end(), is_name_char))
      throw DeckError(line_number(), "bad variable name " + std::string(text) + " in namelist " + std::string(group_));
    return make(TokenKind::name, upper(text));
  }

  const DeckLines& lines_;
  std::size_t line_;
  std::size_t column_;
  std::string_view group_;
  int group_line_;
  std::optional<Token> ahead_;
};

// ---------------------------------------------------------------- numbers

// A Fortran real or integer constant: 135000.  -4.  .40  1.E-3  1.5D0  +7
std::optional<double> fortran_number(std::string_view text) {
  std::size_t i = 0;
  const auto digits = [&] {
    std::size_t count = 0;
    while (i < text.size() && is_digit(text[i])) ++i, ++count;
    return count;
  };
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (i < text.size() && text[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return std::nullopt;
  if (i < text.size() && std::string_view("EeDd").find(text[i]) != std::string_view::npos) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    if (digits() == 0) return std::nullopt;
  }
  if (i != text.size()) return std::nullopt;

  std::string c(text.front() == '+' ? text.substr(1) : text);
  std::replace_if(c.begin(), c.end(), [](char ch) { return ch == 'D' || ch == 'd'; }, 'e');
  double value = 0.0;
  const auto [end, error] = std::from_chars(c.data(), c.data() + c.size(), value);
  if (error != std::errc() || end != c.data() + c.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

// ----------------------------------------------------------------- parser

// Reads the assignments of one group into the store:
//   NAME = v1, v2, 3*v3, ...     NAME(i) = v, ...     (commas or blanks between)
class GroupParser {
 public:
  GroupParser(GroupLexer& lexer, const GroupSpec& group, int group_line, VariableStore& store)
      : lexer_(lexer), group_(group), group_line_(group_line), store_(store) {}

  void read() {
    for (;;) {
      const Token token = lexer_.take();
      if (token.kind == TokenKind::end_of_group) return;
      if (token.kind == TokenKind::end_of_deck)
        throw DeckError(group_line_, "namelist " + group_name() + " is not terminated ($ or &END missing)");
      if (token.kind != TokenKind::name) fail(token.line, "expected a variable name, found " + describe(token));
      read_assignment(token);
    }
  }

 private:
  std::string group_name() const { return std::string(group_.name); }

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw DeckError(line, what + " in namelist " + group_name());
  }

  void read_assignment(const Token& name) {
    const VariableSpec* variable = find_variable(group_, name.text);
    if (variable == nullptr) fail(name.line, "unknown variable " + name.text);
    const std::size_t first = read_subscript(*variable, name);
    const Token equals = lexer_.take();
    if (equals.kind != TokenKind::equals)
      fail(equals.line, "expected = after " + name.text + ", found " + describe(equals));
    const std::vector<double> values = read_values(*variable, first, name);
    store_.set(storage_key(group_, *variable), first, values);
  }

  // "(i)" after an array's name: the values go from element i on. 0-based.
  std::size_t read_subscript(const VariableSpec& variable, const Token& name) {
    if (lexer_.peek().kind != TokenKind::open) return 0;
    lexer_.take();
    if (variable.capacity == 1) fail(name.line, name.text + " is not an array");
    const Token index = lexer_.take();
    const std::optional<double> i = index.kind == TokenKind::number ? fortran_number(index.text) : std::nullopt;
    if (!i || *i != std::floor(*i) || *i < 1.0 || *i > static_cast<double>(variable.capacity))
      fail(index.line, "subscript " + describe(index) + " of " + name.text + " is not an integer from 1 to " +
                           std::to_string(variable.capacity));
    const Token close = lexer_.take();
    if (close.kind != TokenKind::close) fail(close.line, "expected ) after the subscript of " + name.text);
    return static_cast<std::size_t>(*i) - 1;
  }

  std::vector<double> read_values(const VariableSpec& variable, std::size_t first, const Token& name) {
    std::vector<double> values;
    while (lexer_.peek().kind == TokenKind::number) {
      Token value = lexer_.take();
      std::size_t repeat = 1;
      if (lexer_.peek().kind == TokenKind::star) {
        lexer_.take();
        repeat = repeat_count(value, name);
        if (lexer_.peek().kind != TokenKind::number)
          fail(value.line, "repeat count " + value.text + "* of " + name.text + " has no value");
        value = lexer_.take();
      }
      const double number = number_value(variable, value, name);
      if (repeat > variable.capacity - first - values.size()) fail(value.line, too_many_values(variable));
      values.insert(values.end(), repeat, number);
      if (lexer_.peek().kind == TokenKind::comma) {
        lexer_.take();
        if (lexer_.peek().kind == TokenKind::comma)
          fail(lexer_.peek().line, "empty value in " + name.text + " (null values are not read)");
      }
    }
    if (values.empty()) fail(name.line, "no value given for " + name.text);
    return values;
  }

  std::size_t repeat_count(const Token& count, const Token& name) const {
    const std::string& text = count.text;
    if (!std::all_of(text.begin(), text.end(), is_digit))
      fail(count.line, "bad repeat count " + text + "* for " + name.text);
    std::size_t repeat = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), repeat);
    if (error == std::errc::result_out_of_range) return std::numeric_limits<std::size_t>::max();
    if (error != std::errc() || end != text.data() + text.size() || repeat == 0)
      fail(count.line, "bad repeat count " + text + "* for " + name.text);
    return repeat;
  }

  double number_value(const VariableSpec& variable, const Token& value, const Token& name) const {
    const std::optional<double> number = fortran_number(value.text);
    if (!number) fail(value.line, "bad number " + value.text + " for " + name.text);
    if (variable.type == ValueType::integer) {
      if (*number != std::floor(*number)) fail(value.line, name.text + " must be an integer, found " + value.text);
      if (*number < variable.min || *number > variable.max)
        fail(value.line, name.text + " must be from " + std::to_string(static_cast<long long>(variable.min)) +
                             " to " + std::to_string(static_cast<long long>(variable.max)) + ", found " +
                             value.text);
    }
    return *number;
  }

  std::string too_many_values(const VariableSpec& variable) const {
    if (variable.capacity == 1) return std::string(variable.name) + " takes one value";
    return std::string(variable.name) + " has more than " + std::to_string(variable.capacity) + " values";
  }

  GroupLexer& lexer_;
  const GroupSpec& group_;
  int group_line_;
  VariableStore& store_;
};

// ---------------------------------------------- checks after a group read

// The counts a group gives (NX, N, NWT, ...) against the values its arrays hold.
class LengthCheck {
 public:
  LengthCheck(const VariableStore& store, const GroupSpec& group, int line)
      : store_(store), group_(group), line_(line) {}

  std::size_t count(std::string_view name) const {
    return static_cast<std::size_t>(std::max(0, store_.integer(group_, name)));
  }

  void require_given(std::string_view name, const std::string& what) const {
    if (!store_.given(group_, name)) fail(std::string(name) + " is not given (" + what + ")");
  }

  void require(std::string_view array, std::size_t needed, const std::string& counts) const {
    const std::size_t have = store_.length(group_, array);
    if (have < needed)
      fail(std::string(array) + " has " + std::to_string(have) + " values, " + counts + " needs " +
           std::to_string(needed));
  }

  void require_if_given(std::string_view array, std::size_t needed, const std::string& counts) const {
    if (store_.given(group_, array)) require(array, needed, counts);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw DeckError(line_, "namelist " + std::string(group_.name) + ": " + what);
  }

  const VariableStore& store_;
  const GroupSpec& group_;
  int line_;
};

void check_lengths(const VariableStore& store, const GroupSpec& group, int line) {
  const LengthCheck check(store, group, line);
  if (&group == &main_group) {
    check.require_given("NWT", "the number of weights");
    check.require_given("NHF", "the number of runway altitudes");
    check.require("WTL", check.count("NWT"), "NWT");
    check.require("HFL", check.count("NHF"), "NHF");
  } else if (&group == &aero_group) {
    const std::size_t nx = check.count("NX"), ny = check.count("NY"), nz = check.count("NZ");
    check.require("XC", nx, "NX");
    check.require("YC", ny, "NY");
    check.require("ZC", nz, "NZ");
    check.require("CLA", nx * ny * nz, "NX*NY*NZ");
    check.require("CDA", nx * ny * nz, "NX*NY*NZ");
  } else if (&group == &thrust_group) {
    const std::size_t n = check.count("N");
    for (const char* table : {"VKS", "THST", "RDRG", "TIDL"}) check.require(table, n, "N");
    for (const char* table : {"TSLT", "TREV", "DWME"}) check.require_if_given(table, n, "N");
  }
}

// ------------------------------------------------ the store as core types

AtmosphereSpec atmosphere_from(const VariableStore& s) {
  constexpr DayType days[] = {DayType::standard, DayType::tropic, DayType::polar,
                              DayType::hot,      DayType::cold,   DayType::user_temperature};
  AtmosphereSpec a;
  a.day = days[s.integer(main_group, "IATM")];  // 0..5, checked when read
  if (a.day == DayType::user_temperature) a.temperature_F = s.real(main_group, "TEMP");  // 0 if never given
  return a;
}

TakeoffRules takeoff_rules_from(const VariableStore& s) {
  const GroupSpec& g = takeoff_group;
  TakeoffRules r;  // the DATA statements
  r.flap_deg = s.real(g, "DFLP", r.flap_deg);
  r.liftoff_speed_ratio = s.real(g, "VSC", r.liftoff_speed_ratio);
  r.liftoff_load_factor_increment = s.real(g, "DGLO", r.liftoff_load_factor_increment);
  r.rolling_friction = s.real(g, "RCOEF", r.rolling_friction);
  r.braking_friction = s.real(g, "BCOEF", r.braking_friction);
  r.vmcg_kt = s.real(g, "VMCGK", r.vmcg_kt);
  r.vmca_kt = s.real(g, "VMCAK", r.vmca_kt);
  r.rotation_rate_dps = s.real(g, "ROTATN", r.rotation_rate_dps);
  r.reaction_time_s = s.real(g, "TIMR", r.reaction_time_s);
  r.braking_delay_s = s.real(g, "TIMB", r.braking_delay_s);
  return r;
}

LandingRules landing_rules_from(const VariableStore& s) {
  const GroupSpec& g = landing_group;
  LandingRules r;  // the DATA statements
  r.flap_deg = s.real(g, "DFLP", r.flap_deg);
  r.obstacle_height_ft = s.real(g, "HFOB", r.obstacle_height_ft);
  r.rotation_rate_dps = s.real(g, "ROTATN", r.rotation_rate_dps);
  r.brake_delay_s = s.real(g, "TBRK", r.brake_delay_s);
  r.dumper_delay_s = s.real(g, "TSP", r.dumper_delay_s);
  r.reverse_delay_s = s.real(g, "TREV", r.reverse_delay_s);
  r.approach_speed_ratio = s.real(g, "APR", r.approach_speed_ratio);
  r.obstacle_load_factor_increment = s.real(g, "DGTH", r.obstacle_load_factor_increment);
  r.touchdown_load_factor_increment = s.real(g, "DGTD", r.touchdown_load_factor_increment);
  r.rolling_friction = s.real(g, "RCOEF", r.rolling_friction);
  r.braking_friction = s.real(g, "BCOEF", r.braking_friction);
  r.glide_slope_deg = s.real(g, "GAMMA", r.glide_slope_deg);
  r.max_sink_rate_fps = s.real(g, "RS", r.max_sink_rate_fps);
  r.vmcg_kt = s.real(g, "VMCGK", r.vmcg_kt);
  r.vmca_kt = s.real(g, "VMCAK", r.vmca_kt);
  return r;
}

AeroTableData aero_tables_from(const VariableStore& s) {
  const GroupSpec& g = aero_group;
  const auto count = [&](std::string_view name) { return static_cast<std::size_t>(s.integer(g, name)); };
  const std::size_t nx = count("NX"), ny = count("NY"), nz = count("NZ");
  AeroTableData t;
  t.alpha_deg = s.first(g, "XC", nx);
  t.thrust_coefficient = s.first(g, "YC", ny);
  t.flap_deg = s.first(g, "ZC", nz);
  t.lift_coefficient = s.first(g, "CLA", nx * ny * nz);
  t.drag_coefficient = s.first(g, "CDA", nx * ny * nz);
  return t;
}

PropulsionData propulsion_from(const VariableStore& s) {
  const GroupSpec& g = thrust_group;
  const std::size_t n = static_cast<std::size_t>(s.integer(g, "N"));
  const auto optional_table = [&](std::string_view name) {
    return s.given(g, name) ? s.first(g, name, n) : std::vector<double>{};
  };
  constexpr ReverseMode modes[] = {ReverseMode::none, ReverseMode::all_engines, ReverseMode::engine_out_symmetric};
  PropulsionData p;  // ENGNO, SCALE and NENG as loaded
  p.engine_count = s.real(g, "ENGNO", p.engine_count);
  p.scale = s.real(g, "SCALE", p.scale);
  p.thrust_incidence_deg = s.real(g, "THID");
  if (s.given(g, "NENG")) p.reverse_mode = modes[s.integer(g, "NENG")];  // 0..2, checked when read
  p.airspeed_kt = s.first(g, "VKS", n);
  p.max_gross_thrust_lb = s.first(g, "THST", n);
  p.ram_drag_lb = s.first(g, "RDRG", n);
  p.idle_gross_thrust_lb = s.first(g, "TIDL", n);
  p.slot_thrust_lb = optional_table("TSLT");
  p.reverse_thrust_lb = optional_table("TREV");
  p.windmill_drag_lb = optional_table("DWME");
  return p;
}

AlphaLimits alpha_limits_from(const VariableStore& s) {
  return {s.real(aero_group, "ACLMD"), s.real(aero_group, "ALPMX"), s.real(aero_group, "GALMX")};
}

// JFIG never given stays 0, which the core's validate() refuses.
AircraftDefinition aircraft_from(const VariableStore& s, const std::string& name) {
  const GroupSpec& g = aero_group;
  AircraftDefinition a;
  a.name = name;
  a.configuration = static_cast<Configuration>(s.integer(g, "JFIG"));
  a.wing_area_ft2 = s.real(g, "S");
  a.wing_span_ft = s.real(g, "BW");
  a.quarter_chord_height_ft = s.real(g, "C4HT");
  a.wing_incidence_deg = s.real(g, "WINCD");
  a.flat_plate_drag_area_ft2 = s.real(g, "FBP");
  a.lift_dumpers = {s.real(g, "DCLSP"), s.real(g, "DCDSP")};
  a.engine_out_controls = {s.real(g, "EODCL"), s.real(g, "EODCD")};
  a.takeoff_limits = a.landing_limits = alpha_limits_from(s);
  a.aero_tables = aero_tables_from(s);
  a.propulsion = propulsion_from(s);
  return a;
}

// ---------------------------------------------------------- the executive

// PROGRAM MILSTOL: read MAIN; read what INSEQ lists until its 7; execute
// EXSEQ (5 takeoff, 6 landing, 7 next MAIN, 8 end of job).
class DeckReader {
 public:
  explicit DeckReader(std::string_view text) : lines_(text) {}

  Deck read() {
    std::optional<int> main_line = read_group(main_group);
    while (main_line) {
      if (!read_inputs(*main_line)) break;
      if (!execute(*main_line)) break;
      main_line = read_group_if_any(main_group);
    }
    return std::move(deck_);
  }

 private:
  // INSEQ; false when it says 8, the end of the job.
  bool read_inputs(int main_line) {
    const std::vector<double> inseq = store_.values(main_group, "INSEQ");
    for (std::size_t i = 0; i < inseq.size(); ++i) {
      switch (const int code = static_cast<int>(inseq[i])) {
        case 2: read_title_cards(); break;
        case 3: read_group(aero_group); break;
        case 4: read_group(thrust_group); break;
        case 5: read_group(takeoff_group); break;
        case 6: read_group(landing_group); break;
        case 7: return true;
        case 8: return false;
        default: throw sequence_error(main_line, "INSEQ", i, code);
      }
    }
    throw DeckError(main_line, "error in namelist MAIN, INSEQ or EXSEQ: INSEQ has no 7 to end the input");
  }

  // EXSEQ; true when it says 7 (read the next MAIN).
  bool execute(int main_line) {
    const std::vector<double> exseq = store_.values(main_group, "EXSEQ");
    for (std::size_t i = 0; i < exseq.size(); ++i) {
      switch (const int code = static_cast<int>(exseq[i])) {
        case 5: record_run(DeckRun::Kind::takeoff, main_line); break;
        case 6: record_run(DeckRun::Kind::landing, main_line); break;
        case 7: return true;
        case 8: return false;
        default: throw sequence_error(main_line, "EXSEQ", i, code);
      }
    }
    return false;  // EXSEQ ran out: the job ends
  }

  static DeckError sequence_error(int line, const char* sequence, std::size_t index, int code) {
    return DeckError(line, "error in namelist MAIN, INSEQ or EXSEQ: " + std::string(sequence) + "(" +
                               std::to_string(index + 1) + ") = " + std::to_string(code));
  }

  void record_run(DeckRun::Kind kind, int main_line) {
    if (deck_.runs.size() == max_deck_runs)
      throw DeckError(main_line, "the deck asks for more than " + std::to_string(max_deck_runs) + " runs");
    DeckRun run;
    run.kind = kind;
    run.line = main_line;
    run.aircraft = aircraft_from(store_, name_);
    run.weights_lb = store_.first(main_group, "WTL", static_cast<std::size_t>(store_.integer(main_group, "NWT")));
    run.runway_altitudes_ft =
        store_.first(main_group, "HFL", static_cast<std::size_t>(store_.integer(main_group, "NHF")));
    run.headwind_kt = store_.real(main_group, "VWK");
    run.atmosphere = atmosphere_from(store_);
    run.takeoff_rules = takeoff_rules_from(store_);
    run.landing_rules = landing_rules_from(store_);
    deck_.runs.push_back(std::move(run));
  }

  // SKIP: two cards read as they stand.
  void read_title_cards() {
    const std::string_view card1 = take_title_card(1);
    const std::string_view card2 = take_title_card(2);
    deck_.engine_id = trim(columns(card1, 2, 20));
    deck_.title1 = trim(columns(card1, 21, 80));
    deck_.title2 = trim(columns(card2, 1, 80));
    name_ = trim(columns(card1, 1, 80));
  }

  std::string_view take_title_card(int number) {
    const std::string which = "title card " + std::to_string(number);
    if (next_line_ >= lines_.size()) throw DeckError(lines_.last_number(), "missing " + which + ": the deck ends");
    const std::string_view card = lines_[next_line_];
    if (const std::optional<GroupStart> start = group_start(card))
      throw DeckError(number_of(next_line_), "missing " + which + ": found namelist " + start->name);
    ++next_line_;
    return card;
  }

  int read_group(const GroupSpec& group) {
    const std::optional<int> line = read_group_if_any(group);
    if (!line)
      throw DeckError(lines_.last_number(),
                      "expected namelist " + std::string(group.name) + ", found the end of the deck");
    return *line;
  }

  // Reads the next group, which must be `group`; its first line, or nothing
  // when the deck ends first.
  std::optional<int> read_group_if_any(const GroupSpec& group) {
    while (next_line_ < lines_.size() && is_comment_or_blank(lines_[next_line_])) ++next_line_;
    if (next_line_ >= lines_.size()) return std::nullopt;
    const int line = number_of(next_line_);
    const std::optional<GroupStart> start = group_start(lines_[next_line_]);
    const std::string expected = "expected namelist " + std::string(group.name);
    if (!start)
      throw DeckError(line, expected + ", found '" + std::string(trim(lines_[next_line_]).substr(0, 20)) + "'");
    if (find_group(start->name) == nullptr) throw DeckError(line, "unknown namelist " + start->name);
    if (start->name != group.name) throw DeckError(line, expected + ", found namelist " + start->name);

    GroupLexer lexer(lines_, next_line_, start->end_column, group.name, line);
    GroupParser(lexer, group, line, store_).read();
    next_line_ = lexer.next_line_index();
    check_lengths(store_, group, line);
    return line;
  }

  DeckLines lines_;
  std::size_t next_line_ = 0;
  VariableStore store_;
  std::string name_;  // title card 1
  Deck deck_;
};

int line_at(std::string_view text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

}  // namespace

Deck read_deck(std::string_view text) {
  if (text.size() > max_deck_characters)
    throw DeckError(line_at(text, max_deck_characters),
                    "the deck is longer than " + std::to_string(max_deck_characters) + " characters");
  return DeckReader(text).read();
}

AircraftDefinition merged_aircraft(const Deck& deck) {
  if (deck.runs.empty()) throw DeckError(1, "the deck has no takeoff or landing run");
  AircraftDefinition merged = deck.runs.back().aircraft;
  for (const DeckRun& run : deck.runs) {
    if (run.kind == DeckRun::Kind::takeoff) merged.takeoff_limits = run.aircraft.takeoff_limits;
    if (run.kind == DeckRun::Kind::landing) merged.landing_limits = run.aircraft.landing_limits;
  }
  return merged;
}

}  // namespace milstol::api
