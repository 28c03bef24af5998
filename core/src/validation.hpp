#pragma once
// Small checks shared by the validators: each throws InvalidInput naming the
// field and the rule.
#include <cmath>
#include <string>

#include "milstol/errors.hpp"

namespace milstol::check {

inline void finite(double v, const std::string& field) {
  if (!std::isfinite(v)) throw InvalidInput(field, "must be a finite number");
}
inline void positive(double v, const std::string& field) {
  finite(v, field);
  if (!(v > 0.0)) throw InvalidInput(field, "must be > 0");
}
inline void non_negative(double v, const std::string& field) {
  finite(v, field);
  if (v < 0.0) throw InvalidInput(field, "must be >= 0");
}
inline void within(double v, double lo, double hi, const std::string& field) {
  finite(v, field);
  if (v < lo || v > hi) {
    auto text = [](double x) {
      std::string s = std::to_string(x);
      s.erase(s.find_last_not_of('0') + 1);
      if (!s.empty() && s.back() == '.') s.pop_back();
      return s;
    };
    throw InvalidInput(field, "must be between " + text(lo) + " and " + text(hi));
  }
}

}  // namespace milstol::check
