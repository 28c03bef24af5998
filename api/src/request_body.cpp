#include "request_body.hpp"

#include <vector>

#include "json_reader.hpp"
#include "milstol/api/problem.hpp"
#include "milstol/api/text.hpp"

namespace milstol::api {
namespace {

using nlohmann::json;

// nlohmann's own DOM builder (the one json::parse uses), behind a SAX
// handler that keeps where the parser is, so that an error the parser raises
// without a position (a number beyond a double's range) still names its
// field, and that stops a body deeper or larger than the limits before its
// document is built. (json::parse with a callback does the same bookkeeping
// but grows quadratically with the number of values.)
class TrackingDomBuilder {
 public:
  using number_integer_t = json::number_integer_t;
  using number_unsigned_t = json::number_unsigned_t;
  using number_float_t = json::number_float_t;
  using string_t = json::string_t;
  using binary_t = json::binary_t;

  TrackingDomBuilder(json& result, const BodyLimits& limits) : dom_(result, true), limits_(limits) {}

  bool null() { return value() && dom_.null(); }
  bool boolean(bool v) { return value() && dom_.boolean(v); }
  bool number_integer(number_integer_t v) { return value() && dom_.number_integer(v); }
  bool number_unsigned(number_unsigned_t v) { return value() && dom_.number_unsigned(v); }
  bool number_float(number_float_t v, const string_t& s) { return value() && dom_.number_float(v, s); }
  bool string(string_t& v) { return value() && dom_.string(v); }
  bool binary(binary_t& v) { return value() && dom_.binary(v); }
  bool start_object(std::size_t n) { return open(false) && dom_.start_object(n); }
  bool key(string_t& k) {
    frames_.back().key = k;
    return dom_.key(k);
  }
  bool end_object() { return close() && dom_.end_object(); }
  bool start_array(std::size_t n) { return open(true) && dom_.start_array(n); }
  bool end_array() { return close() && dom_.end_array(); }
  template <class Exception>
  bool parse_error(std::size_t position, const std::string& token, const Exception& e) {
    // 406: a number too large for a double (1e309). The JSON is well formed;
    // the value is out of every field's range.
    if (e.id == 406) throw invalid_field(pointer(), "is beyond the range of a number (about +-1.8e308)");
    return dom_.parse_error(position, token, e);
  }

 private:
  struct Frame {
    bool array;
    std::string key;
    size_t index = 0;
  };
  bool value() {
    count();
    element_done();
    return true;
  }
  bool open(bool array) {
    if (frames_.size() >= limits_.max_depth)
      throw Problem(400, "too-deep", "The JSON nests too deeply",
                    "arrays and objects nest more than " + std::to_string(limits_.max_depth) + " levels deep");
    count();
    frames_.push_back({array, {}, 0});
    return true;
  }
  bool close() {
    frames_.pop_back();
    element_done();
    return true;
  }
  void element_done() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  void count() {
    if (++values_ > limits_.max_values)
      throw Problem(413, "too-many-values", "The JSON holds more values than this service reads",
                    "the body has more than " + std::to_string(limits_.max_values) + " JSON values");
  }
  // The pointer of the value being read: the one the parser stopped at.
  std::string pointer() const {
    std::string out;
    for (const Frame& f : frames_) out += "/" + (f.array ? std::to_string(f.index) : pointer_token(f.key));
    return out;
  }

  nlohmann::detail::json_sax_dom_parser<json> dom_;
  const BodyLimits& limits_;
  size_t values_ = 0;
  std::vector<Frame> frames_;
};

}  // namespace

json parse_request_body(std::string_view body, const BodyLimits& limits) {
  if (body.empty()) throw Problem(400, "malformed-json", "The body is not JSON", "the request body is empty");
  if (const auto bad = first_invalid_utf8(body))
    throw Problem(400, "invalid-utf8", "The body is not UTF-8 text",
                  "byte " + std::to_string(*bad) + ": not valid UTF-8 (JSON text must be UTF-8, RFC 8259 section 8.1)");
  json result;
  TrackingDomBuilder builder(result, limits);
  try {
    json::sax_parse(body, &builder);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    const auto colon = what.find("syntax error");
    throw Problem(400, "malformed-json", "The body is not valid JSON",
                  "byte " + std::to_string(e.byte) + ": " +
                      quoted_for_message(colon == std::string::npos ? what : what.substr(colon), 400));
  } catch (const json::exception& e) {
    throw Problem(400, "malformed-json", "The body is not valid JSON", quoted_for_message(e.what(), 400));
  }
  return result;
}

}  // namespace milstol::api
