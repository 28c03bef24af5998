# The reader of original MILSTOL input decks (docs/deck-format.md): the card
# text in, the core's types out. The api serves it as POST /v1/decks.
add_library(milstol_deck
  src/cards.cpp
  src/core_mapping.cpp
  src/deck_reader.cpp
  src/group_lexer.cpp
  src/group_parser.cpp
  src/namelists.cpp
)
add_library(milstol::deck ALIAS milstol_deck)
target_include_directories(milstol_deck PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(milstol_deck PUBLIC milstol::core)
