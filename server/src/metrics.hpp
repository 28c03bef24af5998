#pragma once
// Request counters and latency histograms by route, rendered with the
// service's cache and solver figures in the Prometheus text format.
#include <array>
#include <map>
#include <mutex>
#include <string>

#include "milstol/api/service.hpp"

namespace milstol::server {

class Metrics {
 public:
  void record(const std::string& route, const std::string& method, int status, double seconds);
  void record_shed() { std::lock_guard lock(mutex_); ++shed_; }
  std::string render(const api::ServiceStats& service, const api::LruCache<std::string>::Stats& compression,
                     size_t in_flight, size_t connections, size_t body_bytes_in_flight) const;

  static constexpr std::array<double, 14> bucket_bounds_s = {0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05,
                                                             0.1,    0.25,  0.5,    1.0,   2.5,   5.0,  10.0};

 private:
  struct Histogram {
    std::array<unsigned long long, bucket_bounds_s.size()> buckets{};
    unsigned long long count = 0;
    double sum_s = 0;
  };
  mutable std::mutex mutex_;
  std::map<std::string, std::map<int, unsigned long long>> requests_;  // "method route" -> status -> n
  std::map<std::string, Histogram> latency_;                           // route -> histogram
  unsigned long long shed_ = 0;
};

}  // namespace milstol::server
