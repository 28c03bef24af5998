#pragma once
// HTTP/1.1 request framing (RFC 9112), before any worker sees a request:
// where a request's head ends, how long its body is, and whether the
// framing is one this server accepts. The connection front reads a whole
// request with it (a chunked body decoded, Expect answered) and hands the
// head and the body to a worker.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace milstol::server {

struct FramingLimits {
  size_t max_request_line_bytes = 8192;  // beyond it: 414
  size_t max_header_line_bytes = 8192;   // one header field; beyond it: 400
  size_t max_head_bytes = 32768;         // request line and headers; beyond it: 431
  size_t max_header_count = 100;         // beyond it: 431
  size_t max_body_bytes = 2u << 20;      // beyond it: 413
};

// A refusal decided from the framing alone, answered before routing.
struct FramingError {
  int status = 400;
  std::string type;    // problem slug
  std::string title;
  std::string detail;
};

struct RequestHead {
  std::string method, target, version;
  std::vector<std::pair<std::string, std::string>> headers;  // in order, values trimmed
  std::optional<size_t> content_length;
  bool chunked = false;
  bool expect_continue = false;
  std::string accept_encoding;  // taken out of the head: the server compresses answers itself
  size_t head_bytes = 0;  // the head's length in the input, blank line included

  // The path of the target, without its query (undecoded).
  std::string_view path() const;
};

enum class Progress { incomplete, complete, refused };

// Parses the head at the start of `input`. `incomplete` means more bytes are
// needed (and none of the limits has been passed yet).
Progress parse_head(std::string_view input, const FramingLimits& limits, RequestHead& head, FramingError& error);

// Decodes a chunked body incrementally (RFC 9112 section 7.1), trailers
// discarded.
class ChunkedDecoder {
 public:
  explicit ChunkedDecoder(size_t max_body_bytes) : max_body_bytes_(max_body_bytes) {}
  // Consumes from `input` what belongs to the body and appends its data to
  // `body`; `consumed` says how many bytes of `input` were used.
  Progress feed(std::string_view input, std::string& body, size_t& consumed, FramingError& error);

 private:
  enum class State { size_line, data, data_end, trailer, done };
  State state_ = State::size_line;
  size_t remaining_ = 0;
  size_t max_body_bytes_;
};

// One request read whole.
struct FramedRequest {
  RequestHead head;
  std::string body;  // as its Content-Length framed it, or decoded from its chunks
  std::string remote_ip;
  int remote_port = 0;
  bool last = false;  // the connection closes after it (keep-alive count reached, or stopping)
};

// Puts requests together from the bytes of one connection, one after the
// other: the connection front feeds it as bytes arrive, the HTTP fuzz target
// all at once.
class RequestAssembler {
 public:
  enum class Step { need_more, head_ready, request_ready, refused };
  explicit RequestAssembler(const FramingLimits& limits) : limits_(limits) {}

  // Consumes what it can from the front of `in`. `head_ready` comes once per
  // request, as soon as its head is read (the caller may then admit or refuse
  // its body); `request_ready` when the body is complete too.
  Step step(std::string& in, FramingError& error);
  const RequestHead& head() const { return head_; }
  bool reading_body() const { return in_body_; }
  size_t body_bytes() const { return body_.size(); }       // decoded so far
  size_t body_bytes_received() const { return received_; }  // as sent, since the head
  // After `request_ready`: the request; the assembler is ready for the next
  // one.
  FramedRequest take();

 private:
  const FramingLimits limits_;
  RequestHead head_;
  bool in_body_ = false;
  std::optional<ChunkedDecoder> chunked_;
  std::string body_;
  size_t received_ = 0;
};

}  // namespace milstol::server
