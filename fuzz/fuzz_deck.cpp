// Fuzzes the legacy namelist deck reader.
#include <cstdint>
#include <string_view>

#include "milstol/deck/deck_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace deck = milstol::deck;
  try {
    const deck::Deck d = deck::read_deck(std::string_view(reinterpret_cast<const char*>(data), size));
    if (!d.runs.empty()) (void)deck::merged_aircraft(d);
  } catch (const deck::DeckError&) {
  }
  return 0;
}
