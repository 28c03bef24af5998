#include "aircraft_store.hpp"

#include <utility>

#include "milstol/api/hashing.hpp"
#include "milstol/api/wire.hpp"
#include "milstol/errors.hpp"
#include "milstol/reference_case.hpp"

namespace milstol::api {

Problem unknown_aircraft(const std::string& id, const std::string& pointer) {
  return Problem(404, "unknown-aircraft", "Unknown aircraft id",
                 (pointer.empty() ? "" : pointer + ": ") + "aircraft " + id +
                     " is not stored here (never sent, or evicted from the cache, or this replica restarted): "
                     "POST its definition to /v1/aircraft again, or send it inline as \"aircraft\"",
                 pointer);
}

AircraftStore::AircraftStore(size_t capacity_bytes) : stored_(capacity_bytes) {
  AircraftDefinition sample = reference::sample_aircraft();
  auto stored = std::make_shared<StoredAircraft>();
  stored->id = Service::sample_aircraft_id;
  stored->canonical = canonical_json(sample);
  stored->aircraft = Aircraft::build(std::move(sample));
  stored->builtin = true;
  builtins_[stored->id] = stored;
  builtin_ids_.push_back(stored->id);
  // The same definition posted by a client finds the built-in under its hash.
  auto by_hash = std::make_shared<StoredAircraft>(*stored);
  by_hash->id = aircraft_id(stored->aircraft->definition());
  builtins_[by_hash->id] = by_hash;
}

std::shared_ptr<const StoredAircraft> AircraftStore::store(AircraftDefinition definition, const std::string& pointer,
                                                           bool* created) {
  const std::string id = aircraft_id(definition);
  if (auto b = find_builtin(id)) {
    if (created) *created = false;
    return b;
  }
  if (auto found = stored_.find(id)) {
    if (created) *created = false;
    return found;
  }
  auto stored = std::make_shared<StoredAircraft>();
  stored->id = id;
  stored->canonical = canonical_json(definition);
  try {
    stored->aircraft = Aircraft::build(std::move(definition));
  } catch (const InvalidInput& e) {
    throw invalid_field(pointer + "/" + e.field(), e.rule());
  }
  const size_t bytes = footprint_bytes(*stored);
  const bool inserted = stored_.insert(id, stored, bytes);
  if (created) *created = inserted;
  return stored;
}

std::shared_ptr<const StoredAircraft> AircraftStore::find_builtin(const std::string& id) const {
  const auto it = builtins_.find(id);
  return it == builtins_.end() ? nullptr : it->second;
}

std::shared_ptr<const StoredAircraft> AircraftStore::find(const std::string& id) {
  if (auto b = find_builtin(id)) return b;
  return stored_.find(id);
}

std::shared_ptr<const StoredAircraft> AircraftStore::resolve(ObjectReader& r, const std::string& path_id) {
  const bool inline_definition = r.has("aircraft");
  const bool by_id = r.has("aircraft_id");
  if (!path_id.empty()) {
    if (inline_definition)
      throw invalid_field(r.pointer_of("aircraft"), "must not be given when the path names the aircraft");
    if (by_id && r.string("aircraft_id", "", 100) != path_id)
      throw invalid_field(r.pointer_of("aircraft_id"), "differs from the aircraft id in the path");
    auto found = find(path_id);
    if (!found) throw unknown_aircraft(path_id, "");
    return found;
  }
  if (inline_definition && by_id)
    throw invalid_field("/aircraft_id", "give either \"aircraft\" or \"aircraft_id\", not both");
  if (inline_definition) return store(parse_aircraft(r.raw("aircraft"), r.pointer_of("aircraft")), "/aircraft");
  if (!by_id) throw invalid_field("/aircraft", "is required (or \"aircraft_id\")");
  const std::string id = r.string("aircraft_id", "", 100);
  auto found = find(id);
  if (!found) throw unknown_aircraft(id);
  return found;
}

std::vector<std::shared_ptr<const StoredAircraft>> AircraftStore::builtins() const {
  std::vector<std::shared_ptr<const StoredAircraft>> out;
  for (const std::string& id : builtin_ids_) out.push_back(builtins_.at(id));
  return out;
}

}  // namespace milstol::api
