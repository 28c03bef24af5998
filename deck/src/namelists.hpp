#pragma once
// The namelist dictionary: the variables each group of the listing may set
// (Tables 4-1, 4-3 to 4-6), and one VariableStore that keeps every value read
// so that values persist between group reads, as they did on the CDC.
#include <cstddef>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace milstol::deck {

enum class ValueType { real, integer };

struct VariableSpec {
  std::string_view name;       // as written in the deck
  std::string_view stored_as;  // the variable it sets (TEMF sets TEMP)
  std::size_t capacity;        // how many values it holds; 1 for a scalar
  ValueType type;
  double min, max;             // the range of an integer
  bool in_common;              // one variable for every group that lists it
};

struct GroupSpec {
  std::string_view name;
  std::span<const VariableSpec> variables;
};

extern const GroupSpec main_group;     // MAIN
extern const GroupSpec takeoff_group;  // TAKEOF1
extern const GroupSpec landing_group;  // LAND1
extern const GroupSpec aero_group;     // AERT1
extern const GroupSpec thrust_group;   // THT1

const GroupSpec* find_group(std::string_view name);
const VariableSpec* find_variable(const GroupSpec& group, std::string_view name);
std::string storage_key(const GroupSpec& group, const VariableSpec& variable);

// Every value the deck has set so far. An array is as long as the furthest
// element ever set; an element never set is zero, as in the listing.
class VariableStore {
 public:
  void set(const std::string& key, std::size_t first, const std::vector<double>& values);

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
  std::vector<double> first(const GroupSpec& group, std::string_view name, std::size_t count) const;

  const std::vector<double>& values(const GroupSpec& group, std::string_view name) const;

 private:
  std::map<std::string, std::vector<double>> values_;
  std::vector<double> empty_;
};

// The counts a group gives (NX, N, NWT, ...) against the values its arrays
// hold, after the group is read. Throws DeckError on `line`.
void check_lengths(const VariableStore& store, const GroupSpec& group, int line);

}  // namespace milstol::deck
