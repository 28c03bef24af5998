#pragma once
// The landing half of the TOLD card.
#include "milstol/told.hpp"

namespace milstol::detail {

// The card's landing figures from the 1973 landing `r` run under
// `conditions` (at the landing weight), against the runway's LDA (its TORA
// when no LDA is declared).
ToldLanding landing_card(const LandingResult& r, const Conditions& conditions);

}  // namespace milstol::detail
