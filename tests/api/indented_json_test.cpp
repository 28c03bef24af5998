// indented_json: compact JSON text indented without parsing it, byte for byte
// what nlohmann's dump(2) writes of the same document.
#include "milstol/api/indented_json.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "milstol/api/service.hpp"
#include "milstol/api/text.hpp"

using milstol::api::dump_text;
using milstol::api::indented_json;
using nlohmann::json;

namespace {

void expect_as_dump_indents(const json& j) { EXPECT_EQ(indented_json(dump_text(j)), j.dump(2)) << dump_text(j); }

TEST(IndentedJson, ScalarsAndEmptyContainers) {
  expect_as_dump_indents(json(1.5));
  expect_as_dump_indents(json("text"));
  expect_as_dump_indents(json(nullptr));
  expect_as_dump_indents(json::object());
  expect_as_dump_indents(json::array());
  expect_as_dump_indents(json{{"a", json::array()}, {"b", json::object()}, {"c", {json::array(), json::object()}}});
  EXPECT_EQ(indented_json("{\"a\":[]}"), "{\n  \"a\": []\n}");
}

TEST(IndentedJson, NestedObjectsAndArrays) {
  expect_as_dump_indents(json{{"runs", {{{"cases", {{{"weight_lb", 135000.0}, {"v1_kt", 82.49332030621737}}}}},
                                        {{"line", 56}, {"kind", "landing"}}}},
                              {"titles", {"one", "two"}},
                              {"n", -1e-300},
                              {"ok", true}});
}

TEST(IndentedJson, StringsAreCopiedAsTheyAreWhateverTheyHold) {
  // Brackets, commas, colons and escaped quotes inside strings, control
  // characters written as escapes, UTF-8 as it is.
  expect_as_dump_indents(json{{"a{b", "x:[1,2],\"y\"}"},
                              {"back\\slash", "ends with \\"},
                              {"tab", "\t\n\x01"},
                              {"utf8", "\xC3\xA9\xE2\x82\xAC"},
                              {"list", {"]", "[", "", "\\\""}}});
}

// Strings and numbers of every length around the eight bytes looked at
// together, with a quote or a backslash (escaped) at every place in them.
TEST(IndentedJson, EveryLengthAndEveryPlaceOfAnEscape) {
  for (size_t length = 0; length <= 20; ++length)
    for (size_t at = 0; at <= length; ++at)
      for (const char* special : {"\"", "\\", "\\\"", "\n"}) {
        std::string text(length, 'x');
        text.insert(at, special);
        expect_as_dump_indents(json{{"k" + text, text}, {"list", {text, 1.5, text}}});
      }
  for (double v : {0.0, -0.0, 1.0, 12345678.0, 0.1, 1.0 / 3.0, -1e-300, 123456789012345678.0})
    expect_as_dump_indents(json{{"a", v}, {"b", {v, v}}, {"c", {{"d", v}}}});
}

// The deck's answer: every object's members in key order, so indenting its
// text is what parsing and writing it was (the CLI did that before).
TEST(IndentedJson, TheServiceDeckAnswerAsTheParsedDocumentIndents) {
  std::ifstream in(std::string(MILSTOL_TEST_DATA_DIR) + "/sample-deck.txt", std::ios::binary);
  const std::string deck((std::istreambuf_iterator<char>(in)), {});
  ASSERT_FALSE(deck.empty());
  milstol::api::Service service;
  const std::string body = service.deck(deck).body;
  const json parsed = json::parse(body);
  ASSERT_EQ(parsed.at("runs").size(), 2u);
  EXPECT_EQ(dump_text(parsed), body);
  EXPECT_EQ(indented_json(body), parsed.dump(2));
}

// Written in pieces, the same text in the same order, each piece at most the
// piece size unless one token (here the longest string) is longer.
TEST(IndentedJson, WrittenInPiecesIsTheSameText) {
  const json j{{"runs", {{{"cases", {{{"weight_lb", 135000.0}, {"message", "a long string, with \"[{,:\" in it"}}}}},
                         {{"line", 56}, {"kind", "landing"}, {"empty", json::object()}}}},
               {"titles", {"one", "two"}}};
  const std::string compact = dump_text(j);
  const size_t longest_token = std::string("\"a long string, with \\\"[{,:\\\" in it\"").size();
  for (size_t piece_bytes : {size_t{1}, size_t{7}, size_t{64}, size_t{1} << 16}) {
    std::string joined;
    size_t pieces = 0;
    milstol::api::write_indented_json(
        compact,
        [&](std::string_view piece) {
          ++pieces;
          EXPECT_FALSE(piece.empty());
          EXPECT_LE(piece.size(), std::max(piece_bytes, longest_token)) << piece;
          joined += piece;
        },
        piece_bytes);
    EXPECT_EQ(joined, j.dump(2)) << piece_bytes;
    EXPECT_EQ(pieces > 1, piece_bytes < j.dump(2).size()) << piece_bytes;
  }
}

}  // namespace
