// SplicedObject: a head object and members that are already JSON text, as the
// service answers with cached results.
#include "spliced_json.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "milstol/api/text.hpp"

using milstol::api::dump_text;
using milstol::api::SplicedObject;
using nlohmann::json;

namespace {

TEST(SplicedObject, HeadMembersThenTheRawValuesAsTheyAre) {
  const json head{{"aircraft_id", "x"}, {"rules", {{"vmcg_kt", 65.0}}}};
  const std::string raw = "{\"status\":\"balanced\",\"v1_kt\":82.49301}";
  const std::string text = SplicedObject(head).add("result", raw).add("count", "2").finish();
  EXPECT_EQ(text, "{\"aircraft_id\":\"x\",\"rules\":{\"vmcg_kt\":65.0},"
                  "\"result\":{\"status\":\"balanced\",\"v1_kt\":82.49301},\"count\":2}");
  // The same bytes as the head's own text with the members written after it.
  std::string by_hand = dump_text(head);
  by_hand.pop_back();
  EXPECT_EQ(text, by_hand + ",\"result\":" + raw + ",\"count\":2}");
  const json back = json::parse(text);
  EXPECT_EQ(back["result"]["v1_kt"], 82.49301);
  EXPECT_EQ(back["rules"], head["rules"]);
}

TEST(SplicedObject, AnEmptyHeadTakesNoLeadingComma) {
  EXPECT_EQ(SplicedObject(json::object()).add("cases", "[1,2]").finish(), "{\"cases\":[1,2]}");
  EXPECT_EQ(SplicedObject(json::object()).finish(), "{}");
}

TEST(SplicedObject, TheMembersOfAnotherObject) {
  const json head{{"aircraft_id", "x"}};
  EXPECT_EQ(SplicedObject(head).add_members_of("{\"base\":{\"valid\":true},\"solver_runs\":9}").finish(),
            "{\"aircraft_id\":\"x\",\"base\":{\"valid\":true},\"solver_runs\":9}");
  EXPECT_EQ(SplicedObject(head).add_members_of("{}").finish(), "{\"aircraft_id\":\"x\"}");
  EXPECT_EQ(SplicedObject(json::object()).add_members_of("{\"a\":1}").add("b", "2").finish(), "{\"a\":1,\"b\":2}");
}

TEST(SplicedObject, KeysAreWrittenAsJsonStrings) {
  const std::string text = SplicedObject(json::object()).add("say \"hi\"", "true").finish();
  EXPECT_EQ(text, "{\"say \\\"hi\\\"\":true}");
  EXPECT_EQ(json::parse(text).at("say \"hi\""), true);
}

TEST(SplicedObject, RefusesWhatIsNotAnObject) {
  EXPECT_THROW((void)SplicedObject(json::array()), std::logic_error);
  EXPECT_THROW(SplicedObject(json{{"a", 1}}).add_members_of("[1]"), std::logic_error);
  EXPECT_THROW(SplicedObject(json{{"a", 1}}).add_members_of(""), std::logic_error);
}

}  // namespace

// KeyOrderedObject: members in key order, whichever way they were added, the
// same bytes as the object parsed and written whole.
TEST(KeyOrderedObject, MembersInKeyOrderAsTheWholeObjectIsWritten) {
  using milstol::api::KeyOrderedObject;
  const json conditions{{"weight_lb", 135000.0}, {"atmosphere", {{"day", "hot"}}}, {"runway_altitude_ft", 2500.0}};
  const std::string raw = "{\"v1_kt\":82.49332030621737,\"warnings\":[]}";
  const std::string text = KeyOrderedObject().add_members(conditions).add("takeoff", raw).add("landing", "{}").finish();
  EXPECT_EQ(text, "{\"atmosphere\":{\"day\":\"hot\"},\"landing\":{},\"runway_altitude_ft\":2500.0,"
                  "\"takeoff\":{\"v1_kt\":82.49332030621737,\"warnings\":[]},\"weight_lb\":135000.0}");
  json whole = conditions;
  whole["takeoff"] = json::parse(raw);
  whole["landing"] = json::object();
  EXPECT_EQ(text, dump_text(whole));
  EXPECT_EQ(KeyOrderedObject().finish(), "{}");
  EXPECT_EQ(KeyOrderedObject().add("say \"hi\"", "1").finish(), "{\"say \\\"hi\\\"\":1}");
  EXPECT_THROW(KeyOrderedObject().add_members(json::array()), std::logic_error);
}

TEST(KeyOrderedObject, TheMembersOfAnObjectsText) {
  using milstol::api::KeyOrderedObject;
  const json conditions{{"atmosphere", {{"day", "hot"}, {"list", {1, "a,}"}}}},
                        {"esc\"aped", "x"},
                        {"weight_lb", 135000.0}};
  const std::string text = KeyOrderedObject().add_members_of(dump_text(conditions)).add("landing", "{}").finish();
  json whole = conditions;
  whole["landing"] = json::object();
  EXPECT_EQ(text, dump_text(whole));
  EXPECT_EQ(KeyOrderedObject().add_members_of("{}").finish(), "{}");
  EXPECT_THROW(KeyOrderedObject().add_members_of("[1]"), std::logic_error);
  EXPECT_THROW(KeyOrderedObject().add_members_of("{\"a\":{}"), std::logic_error);
}

// A member written in place, at its turn in key order, into text that is
// already there: the same bytes as the whole document written by dump_text().
TEST(KeyOrderedObject, AMemberWrittenInPlaceAppendedToText) {
  using milstol::api::KeyOrderedObject;
  const json inner{{"b", {1.5, "x"}}, {"a", nullptr}};
  const std::string inner_text = dump_text(inner);
  std::string out = "[true,";
  int calls = 0;
  KeyOrderedObject()
      .add("zeta", "2")
      .add_written("mid", [&](std::string& o) {
        ++calls;
        KeyOrderedObject().add_members_of(inner_text).add("c", "[]").finish_into(o);
      })
      .add_members(json{{"alpha", "a\"q"}, {"omega", 0.1}})
      .finish_into(out);
  out += ']';
  EXPECT_EQ(calls, 1);
  json mid = inner;
  mid["c"] = json::array();
  const json whole = json::array({true, {{"zeta", 2}, {"mid", mid}, {"alpha", "a\"q"}, {"omega", 0.1}}});
  EXPECT_EQ(out, dump_text(whole));
  EXPECT_EQ(out, "[true,{\"alpha\":\"a\\\"q\",\"mid\":{\"a\":null,\"b\":[1.5,\"x\"],\"c\":[]},\"omega\":0.1,\"zeta\":2}]");
}

TEST(SplicedObject, AHeadGivenAsText) {
  EXPECT_EQ(SplicedObject::of_text("{\"a\":1}").add("b", "2").finish(), "{\"a\":1,\"b\":2}");
  EXPECT_EQ(SplicedObject::of_text("{}").add("b", "2").finish(), "{\"b\":2}");
  EXPECT_THROW(SplicedObject::of_text("[]"), std::logic_error);
}
