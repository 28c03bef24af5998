#include "grid_axes.hpp"

#include "milstol/api/wire.hpp"
#include "milstol/errors.hpp"

namespace milstol::api {
namespace {

// Checks every value of an axis with the core's rules, naming the element
// that breaks one.
void validate_axis(const std::vector<double>& values, const std::string& pointer,
                   const std::function<Conditions(double)>& make) {
  for (size_t i = 0; i < values.size(); ++i) {
    try {
      validate(make(values[i]));
    } catch (const InvalidInput& e) {
      throw invalid_field(pointer + "/" + std::to_string(i), e.rule());
    }
  }
}

}  // namespace

Grid read_grid_axes(ObjectReader& r, HeadwindInput headwind) {
  Grid g;
  constexpr size_t max_axis = 1000;
  g.weights_lb = r.numbers("weights_lb", true, max_axis);
  g.altitudes_ft = r.has("runway_altitudes_ft") ? r.numbers("runway_altitudes_ft", true, max_axis)
                                                : std::vector<double>{0.0};
  if (headwind == HeadwindInput::single) g.headwinds_kt = {r.number("headwind_kt", 0.0)};
  else g.headwinds_kt = r.has("headwinds_kt") ? r.numbers("headwinds_kt", true, max_axis) : std::vector<double>{0.0};
  if (r.has("atmospheres")) {
    const json& list = r.raw("atmospheres");
    if (!list.is_array() || list.size() > 20)
      throw invalid_field("/atmospheres", "must be an array of at most 20 atmospheres");
    for (size_t i = 0; i < list.size(); ++i)
      g.atmospheres.push_back(parse_atmosphere(list[i], "/atmospheres/" + std::to_string(i)));
  } else {
    g.atmospheres.push_back({});
  }
  for (const char* axis : {"weights_lb", "runway_altitudes_ft", "headwinds_kt", "atmospheres"}) {
    const bool empty = (std::string(axis) == "weights_lb" && g.weights_lb.empty()) ||
                       (std::string(axis) == "runway_altitudes_ft" && g.altitudes_ft.empty()) ||
                       (std::string(axis) == "headwinds_kt" && g.headwinds_kt.empty()) ||
                       (std::string(axis) == "atmospheres" && g.atmospheres.empty());
    if (empty) throw invalid_field("/" + std::string(axis), "must not be empty");
  }
  if (r.has("takeoff_rules")) g.takeoff = parse_takeoff_rules(r.raw("takeoff_rules"), "/takeoff_rules");
  if (r.has("landing_rules")) g.landing = parse_landing_rules(r.raw("landing_rules"), "/landing_rules");
  if (!g.takeoff && !g.landing)
    throw invalid_field("/takeoff_rules", "give \"takeoff_rules\", \"landing_rules\" or both");
  return g;
}

void check_grid_size(size_t cases, size_t max_cases, const std::string& how) {
  if (cases > max_cases)
    throw Problem(422, "grid-too-large", "The grid has more cases than this service solves in one request",
                  "/weights_lb: the grid has " + std::to_string(cases) + " cases" + how + "; at most " +
                      std::to_string(max_cases) + " (split it into several requests)",
                  "/weights_lb");
}

void validate_grid_axes(const Grid& g, HeadwindInput headwind) {
  validate_axis(g.weights_lb, "/weights_lb", [](double w) { return Conditions{w, 0, 0, {}}; });
  if (headwind == HeadwindInput::single) {
    try {
      validate(Conditions{1000, 0, g.headwinds_kt.front(), {}});
    } catch (const InvalidInput& e) {
      throw invalid_field("/headwind_kt", e.rule());
    }
  } else {
    validate_axis(g.headwinds_kt, "/headwinds_kt", [](double v) { return Conditions{1000, 0, v, {}}; });
  }
  for (const AtmosphereSpec& atm : g.atmospheres)
    validate_axis(g.altitudes_ft, "/runway_altitudes_ft", [&](double h) { return Conditions{1000, h, 0, atm}; });
}

}  // namespace milstol::api
