#include <string>

#include "milstol/planner.hpp"
#include "milstol/errors.hpp"
#include "validation.hpp"

namespace milstol {
namespace {

bool declared_tora(const ChartRequest& r) { return r.runway && r.runway->distances.takeoff_run_available_ft; }
bool declared_lda(const ChartRequest& r) { return r.runway && r.runway->distances.landing_distance_available_ft; }
bool takeoff_limit_asked(const ChartRequest& r) { return r.takeoff_distance_available_ft || declared_tora(r); }
bool landing_limit_asked(const ChartRequest& r) { return r.landing_distance_available_ft || declared_lda(r); }

Conditions at(const ChartRequest& r, double weight_lb, double altitude_ft, const AtmosphereSpec& atmosphere) {
  Conditions c{weight_lb, altitude_ft, r.headwind_kt, atmosphere};
  c.runway = r.runway;
  c.wind = r.wind;
  return c;
}

// Every case the chart will run is valid, checked before any runs, with the
// field named as the request names it.
void validate_request(const ChartRequest& request, const TakeoffRules* takeoff_rules,
                      const LandingRules* landing_rules) {
  if (request.weights_lb.empty()) throw InvalidInput("weights_lb", "must not be empty");
  if (request.runway_altitudes_ft.empty()) throw InvalidInput("runway_altitudes_ft", "must not be empty");
  if (request.atmospheres.empty()) throw InvalidInput("atmospheres", "must not be empty");
  if (request.takeoff_distance_available_ft)
    check::positive(*request.takeoff_distance_available_ft, "takeoff_distance_available_ft");
  if (request.landing_distance_available_ft)
    check::positive(*request.landing_distance_available_ft, "landing_distance_available_ft");
  if (request.takeoff_distance_available_ft && declared_tora(request))
    throw InvalidInput("takeoff_distance_available_ft", "must be absent with the runway's declared distances");
  if (request.landing_distance_available_ft && declared_lda(request))
    throw InvalidInput("landing_distance_available_ft", "must be absent with the runway's declared distances");
  const bool limits = takeoff_limit_asked(request) || landing_limit_asked(request);
  if (limits) {
    check::positive(request.min_weight_lb, "min_weight_lb");
    check::finite(request.max_weight_lb, "max_weight_lb");
    if (!(request.max_weight_lb > request.min_weight_lb))
      throw InvalidInput("max_weight_lb", "must be > min_weight_lb");
  }
  for (size_t j = 0; j < request.runway_altitudes_ft.size(); ++j) {
    for (size_t k = 0; k < request.atmospheres.size(); ++k) {
      for (size_t i = 0; i < request.weights_lb.size(); ++i) {
        try {
          validate(at(request, request.weights_lb[i], request.runway_altitudes_ft[j], request.atmospheres[k]));
        } catch (const InvalidInput& e) {
          if (e.field() == "weight_lb") throw InvalidInput("weights_lb/" + std::to_string(i), e.rule());
          if (e.field() == "runway_altitude_ft")
            throw InvalidInput("runway_altitudes_ft/" + std::to_string(j), e.rule());
          if (e.field().starts_with("atmosphere/"))
            throw InvalidInput("atmospheres/" + std::to_string(k) + e.field().substr(10), e.rule());
          throw;
        }
      }
    }
  }
  if (takeoff_rules) validate(*takeoff_rules);
  if (landing_rules) validate(*landing_rules);
}

}  // namespace

std::vector<ChartCurve> chart_curves(const Aircraft& aircraft, const ChartRequest& request,
                                     const TakeoffRules* takeoff_rules, const LandingRules* landing_rules,
                                     const SolveOptions& options) {
  validate_request(request, takeoff_rules, landing_rules);
  SolveOptions summary = options;
  summary.record_history = false;
  std::vector<ChartCurve> curves;
  curves.reserve(request.runway_altitudes_ft.size() * request.atmospheres.size());
  for (double altitude_ft : request.runway_altitudes_ft) {
    for (const AtmosphereSpec& atmosphere : request.atmospheres) {
      ChartCurve curve;
      curve.runway_altitude_ft = altitude_ft;
      curve.atmosphere = atmosphere;
      curve.points.reserve(request.weights_lb.size());
      for (double weight_lb : request.weights_lb) {
        const Conditions c = at(request, weight_lb, altitude_ft, atmosphere);
        ChartPoint point;
        point.weight_lb = weight_lb;
        if (takeoff_rules) point.takeoff = solve_takeoff(aircraft, c, *takeoff_rules, summary);
        if (landing_rules) point.landing = solve_landing(aircraft, c, *landing_rules, summary);
        curve.points.push_back(std::move(point));
      }
      WeightLimitQuery query;
      query.conditions = at(request, request.min_weight_lb, altitude_ft, atmosphere);
      query.min_weight_lb = request.min_weight_lb;
      query.max_weight_lb = request.max_weight_lb;
      if (takeoff_rules && takeoff_limit_asked(request)) {
        query.distance_available_ft = request.takeoff_distance_available_ft.value_or(0.0);
        curve.takeoff_limit = takeoff_weight_limit(aircraft, query, *takeoff_rules, summary);
      }
      if (landing_rules && landing_limit_asked(request)) {
        query.distance_available_ft = request.landing_distance_available_ft.value_or(0.0);
        curve.landing_limit = landing_weight_limit(aircraft, query, *landing_rules, summary);
      }
      curves.push_back(std::move(curve));
    }
  }
  return curves;
}

}  // namespace milstol
