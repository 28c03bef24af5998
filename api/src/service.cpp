// The service's state and what it reports; the routes are in a file per
// resource (service.hpp lists them).
#include "milstol/api/service.hpp"

#include <memory>
#include <thread>

#include "service_state.hpp"

namespace milstol::api {

unsigned ServiceState::threads() const {
  return config.matrix_threads ? config.matrix_threads : std::thread::hardware_concurrency();
}

Service::Service(ServiceConfig config) : state_(std::make_shared<ServiceState>(config)) {}

const ServiceConfig& Service::config() const { return state_->config; }

ServiceStats Service::stats() const {
  const SolverCounters& c = state_->counters;
  return {state_->aircraft.stats(),    state_->results.stats(),       c.solves_takeoff.load(),
          c.solves_landing.load(),     c.balance_iterations.load(),   c.stall_iterations.load(),
          c.not_converged.load()};
}

}  // namespace milstol::api
