#pragma once
#include <stdexcept>
#include <string>

namespace milstol {

// An input that the solver refuses. `field` is a path in the wire format's
// terms ("aero_tables/alpha_deg/3", "weight_lb"), relative to the object that
// was validated; `rule` says what the value broke ("must be > 0").
class InvalidInput : public std::invalid_argument {
 public:
  InvalidInput(std::string field, std::string rule)
      : std::invalid_argument(field + ": " + rule), field_(std::move(field)), rule_(std::move(rule)) {}

  const std::string& field() const noexcept { return field_; }
  const std::string& rule() const noexcept { return rule_; }

  // The same error seen from an enclosing object: prefix + "/" + field.
  InvalidInput nested_in(const std::string& prefix) const {
    return InvalidInput(prefix.empty() ? field_ : prefix + "/" + field_, rule_);
  }

 private:
  std::string field_;
  std::string rule_;
};

}  // namespace milstol
