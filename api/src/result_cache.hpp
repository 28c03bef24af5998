#pragma once
// The results the service has computed, as the JSON text it answered, kept
// by what they depend on and dropped least recently used first.
#include <memory>
#include <string>
#include <utility>

#include "milstol/api/lru_cache.hpp"

namespace milstol::api {

// What a result depends on: the phase (or analysis), the aircraft, the
// canonical inputs, rules and options.
std::string result_key(const char* phase, const std::string& aircraft, const std::string& inputs,
                       const std::string& rules, const std::string& options);

// The allocations around one cache entry besides its text: a hash node, a
// list node, a shared_ptr control block, with malloc's headers (an estimate;
// docs/performance.md compares the accounted bytes with the RSS).
constexpr size_t entry_overhead_bytes = 192;

class ResultCache {
 public:
  explicit ResultCache(size_t capacity_bytes) : cache_(capacity_bytes) {}

  // The result JSON for one case (or analysis), from the cache or solved now
  // by `solve`, which returns the JSON and whether it may be cached (a run
  // cut short by the deadline says nothing about its inputs and is not kept).
  template <typename Solve>
  std::shared_ptr<const std::string> cached(const char* phase, const std::string& aircraft_id,
                                            const std::string& inputs, const std::string& rules_json,
                                            const std::string& options, bool* hit, Solve&& solve) {
    const std::string key = result_key(phase, aircraft_id, inputs, rules_json, options);
    if (auto found = cache_.find(key)) {
      *hit = true;
      return found;
    }
    *hit = false;
    auto [text, cacheable] = solve();
    text.shrink_to_fit();  // dump() leaves up to twice the capacity it needs
    auto body = std::make_shared<const std::string>(std::move(text));
    // What the entry holds: the text, the key in the index and in the list,
    // and the nodes and control block around them.
    if (cacheable) cache_.insert(key, body, body->capacity() + 2 * key.capacity() + entry_overhead_bytes);
    return body;
  }

  LruCache<std::string>::Stats stats() const { return cache_.stats(); }

 private:
  LruCache<std::string> cache_;
};

}  // namespace milstol::api
