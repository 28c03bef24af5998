#pragma once
// The aircraft the service knows: the built-in sample and the definitions
// clients sent, by content id, dropped least recently used first.
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "json_reader.hpp"
#include "milstol/api/lru_cache.hpp"
#include "milstol/api/problem.hpp"
#include "milstol/api/service.hpp"

namespace milstol::api {

// `pointer` is the request field that named the id, empty when the path did.
Problem unknown_aircraft(const std::string& id, const std::string& pointer = "/aircraft_id");

// What a stored aircraft is charged in its store: its canonical JSON and the
// tables built from it (about twice the JSON), plus the entry itself.
inline size_t footprint_bytes(const StoredAircraft& a) { return a.canonical.size() * 3 + 1024; }

class AircraftStore {
 public:
  // With the report's sample built in, under Service::sample_aircraft_id and
  // under its content id.
  explicit AircraftStore(size_t capacity_bytes);

  // Validates, builds and stores a definition; `created` says whether it was
  // new. A definition the core refuses is a Problem naming `pointer`'s field.
  std::shared_ptr<const StoredAircraft> store(AircraftDefinition definition, const std::string& pointer,
                                              bool* created = nullptr);
  // A built-in or a stored aircraft; null when neither.
  std::shared_ptr<const StoredAircraft> find(const std::string& id);
  // The aircraft of a request: "aircraft" inline, "aircraft_id", or the id
  // in the path (`path_id`, empty when the path names none): exactly one.
  std::shared_ptr<const StoredAircraft> resolve(ObjectReader& r, const std::string& path_id);

  // The built-ins by their readable ids, in the order they are listed.
  std::vector<std::shared_ptr<const StoredAircraft>> builtins() const;
  // The ids of the stored definitions, most recently used first.
  std::vector<std::string> stored_ids() const { return stored_.keys(); }
  LruCache<StoredAircraft>::Stats stats() const { return stored_.stats(); }

 private:
  std::shared_ptr<const StoredAircraft> find_builtin(const std::string& id) const;

  LruCache<StoredAircraft> stored_;
  std::unordered_map<std::string, std::shared_ptr<const StoredAircraft>> builtins_;  // by readable id and by hash
  std::vector<std::string> builtin_ids_;                                             // the readable ones, listed
};

}  // namespace milstol::api
