#include "namelists.hpp"

#include <algorithm>
#include <stdexcept>

#include "milstol/deck/deck_reader.hpp"

namespace milstol::deck {
namespace {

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

}  // namespace

const GroupSpec main_group{"MAIN", main_variables};
const GroupSpec takeoff_group{"TAKEOF1", takeoff_variables};
const GroupSpec landing_group{"LAND1", landing_variables};
const GroupSpec aero_group{"AERT1", aero_variables};
const GroupSpec thrust_group{"THT1", thrust_variables};

namespace {

const GroupSpec* const all_groups[] = {&main_group, &takeoff_group, &landing_group, &aero_group, &thrust_group};

}  // namespace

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

void VariableStore::set(const std::string& key, std::size_t first, const std::vector<double>& values) {
  std::vector<double>& stored = values_[key];
  if (stored.size() < first + values.size()) stored.resize(first + values.size(), 0.0);
  std::copy(values.begin(), values.end(), stored.begin() + static_cast<std::ptrdiff_t>(first));
}

std::vector<double> VariableStore::first(const GroupSpec& group, std::string_view name, std::size_t count) const {
  std::vector<double> v = values(group, name);
  v.resize(count, 0.0);
  return v;
}

const std::vector<double>& VariableStore::values(const GroupSpec& group, std::string_view name) const {
  const VariableSpec* variable = find_variable(group, name);
  if (variable == nullptr) throw std::logic_error("deck reader: no variable " + std::string(name));
  const auto found = values_.find(storage_key(group, *variable));
  return found == values_.end() ? empty_ : found->second;
}

namespace {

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

}  // namespace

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

}  // namespace milstol::deck
