#pragma once
// Reads the assignments of one namelist group into the store:
//   NAME = v1, v2, 3*v3, ...     NAME(i) = v, ...     (commas or blanks between)
#include <cstddef>
#include <string>
#include <vector>

#include "group_lexer.hpp"
#include "namelists.hpp"

namespace milstol::deck {

class GroupParser {
 public:
  GroupParser(GroupLexer& lexer, const GroupSpec& group, int group_line, VariableStore& store)
      : lexer_(lexer), group_(group), group_line_(group_line), store_(store) {}

  // Up to the group's terminator; throws DeckError naming the line.
  void read();

 private:
  std::string group_name() const { return std::string(group_.name); }
  [[noreturn]] void fail(int line, const std::string& what) const;

  void read_assignment(const Token& name);
  std::size_t read_subscript(const VariableSpec& variable, const Token& name);
  std::vector<double> read_values(const VariableSpec& variable, std::size_t first, const Token& name);
  std::size_t repeat_count(const Token& count, const Token& name) const;
  double number_value(const VariableSpec& variable, const Token& value, const Token& name) const;
  std::string too_many_values(const VariableSpec& variable) const;

  GroupLexer& lexer_;
  const GroupSpec& group_;
  int group_line_;
  VariableStore& store_;
};

}  // namespace milstol::deck
