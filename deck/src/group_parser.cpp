#include "group_parser.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>

#include "milstol/deck/deck_reader.hpp"

namespace milstol::deck {

void GroupParser::read() {
  for (;;) {
    const Token token = lexer_.take();
    if (token.kind == TokenKind::end_of_group) return;
    if (token.kind == TokenKind::end_of_deck)
      throw DeckError(group_line_, "namelist " + group_name() + " is not terminated ($ or &END missing)");
    if (token.kind != TokenKind::name) fail(token.line, "expected a variable name, found " + describe(token));
    read_assignment(token);
  }
}

void GroupParser::fail(int line, const std::string& what) const {
  throw DeckError(line, what + " in namelist " + group_name());
}

void GroupParser::read_assignment(const Token& name) {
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
std::size_t GroupParser::read_subscript(const VariableSpec& variable, const Token& name) {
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

std::vector<double> GroupParser::read_values(const VariableSpec& variable, std::size_t first, const Token& name) {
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

std::size_t GroupParser::repeat_count(const Token& count, const Token& name) const {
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

double GroupParser::number_value(const VariableSpec& variable, const Token& value, const Token& name) const {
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

std::string GroupParser::too_many_values(const VariableSpec& variable) const {
  if (variable.capacity == 1) return std::string(variable.name) + " takes one value";
  return std::string(variable.name) + " has more than " + std::to_string(variable.capacity) + " values";
}

}  // namespace milstol::deck
