// Fuzzes the legacy namelist deck reader.
#include <cstdint>
#include <string_view>

#include "milstol/api/deck.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const milstol::api::Deck deck = milstol::api::read_deck(std::string_view(reinterpret_cast<const char*>(data), size));
    if (!deck.runs.empty()) (void)milstol::api::merged_aircraft(deck);
  } catch (const milstol::api::DeckError&) {
  }
  return 0;
}
