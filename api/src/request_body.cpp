#include "request_body.hpp"

#include <vector>

#include "json_reader.hpp"
#include "milstol/api/problem.hpp"
#include "milstol/api/text.hpp"

namespace milstol::api {
namespace {

using nlohmann::json;

// Where the parser is: one frame per open array or object, so that an error
// the parser raises without a position (a number beyond a double's range)
// can still name the field by its JSON pointer.
class ParsePosition {
 public:
  ParsePosition(size_t max_depth, size_t max_values) : max_depth_(max_depth), max_values_(max_values) {}

  bool on_event(int depth, json::parse_event_t event) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        if (static_cast<size_t>(depth) >= max_depth_)
          throw Problem(400, "too-deep", "The JSON nests too deeply",
                        "arrays and objects nest more than " + std::to_string(max_depth_) + " levels deep");
        count_value();
        frames_.push_back({event == json::parse_event_t::array_start, {}, 0});
        break;
      case json::parse_event_t::key:
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames_.pop_back();
        element_done();
        break;
      case json::parse_event_t::value:
        count_value();
        element_done();
        break;
    }
    return true;
  }
  void on_key(const json& parsed) {
    if (!frames_.empty() && parsed.is_string()) frames_.back().key = parsed.get<std::string>();
  }

  // The pointer of the value being read when the parser stopped.
  std::string pointer() const {
    std::string out;
    for (const Frame& f : frames_)
      out += "/" + (f.array ? std::to_string(f.index) : pointer_token(f.key));
    return out;
  }

 private:
  struct Frame {
    bool array;
    std::string key;
    size_t index;
  };
  void element_done() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  void count_value() {
    if (++values_ > max_values_)
      throw Problem(413, "too-many-values", "The JSON holds more values than this service reads",
                    "the body has more than " + std::to_string(max_values_) + " JSON values");
  }

  size_t max_depth_, max_values_;
  size_t values_ = 0;
  std::vector<Frame> frames_;
};

}  // namespace

json parse_request_body(std::string_view body, const BodyLimits& limits) {
  if (body.empty()) throw Problem(400, "malformed-json", "The body is not JSON", "the request body is empty");
  if (const auto bad = first_invalid_utf8(body))
    throw Problem(400, "invalid-utf8", "The body is not UTF-8 text",
                  "byte " + std::to_string(*bad) + ": not valid UTF-8 (JSON text must be UTF-8, RFC 8259 section 8.1)");
  ParsePosition position(limits.max_depth, limits.max_values);
  const json::parser_callback_t track = [&](int depth, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::key) position.on_key(parsed);
    return position.on_event(depth, event);
  };
  try {
    return json::parse(body, track);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    const auto colon = what.find("syntax error");
    throw Problem(400, "malformed-json", "The body is not valid JSON",
                  "byte " + std::to_string(e.byte) + ": " + (colon == std::string::npos ? what : what.substr(colon)));
  } catch (const json::out_of_range& e) {
    // 406: a number too large for a double (1e309). The JSON is well formed;
    // the value is out of every field's range.
    const std::string pointer = position.pointer();
    throw invalid_field(pointer, "is beyond the range of a number (about +-1.8e308)");
  } catch (const json::exception& e) {
    throw Problem(400, "malformed-json", "The body is not valid JSON", quoted_for_message(e.what()));
  }
}

}  // namespace milstol::api
