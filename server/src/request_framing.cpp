#include "request_framing.hpp"

#include <algorithm>

#include "text_lists.hpp"

namespace milstol::server {
namespace {

FramingError refuse(int status, std::string type, std::string title, std::string detail) {
  return {status, std::move(type), std::move(title), std::move(detail)};
}

FramingError bad_framing(std::string detail) {
  return refuse(400, "http-400", "The request is not well-formed HTTP/1.1", std::move(detail));
}

bool is_tchar(unsigned char c) {  // RFC 9110 section 5.6.2
  if (c >= '0' && c <= '9') return true;
  if ((c | 0x20) >= 'a' && (c | 0x20) <= 'z') return true;
  return std::string_view("!#$%&'*+-.^_`|~").find(static_cast<char>(c)) != std::string_view::npos;
}

bool is_field_char(unsigned char c) { return c == '\t' || (c >= 0x20 && c != 0x7F); }  // VCHAR, SP, obs-text

// The next line of `input` from `at`, without its terminator (CRLF, or a bare
// LF, which RFC 9112 section 2.2 lets a recipient accept). `end` is where the
// line after it starts; false when no terminator is in `input` yet.
bool next_line(std::string_view input, size_t at, std::string_view& line, size_t& end, bool& bare_cr) {
  const size_t lf = input.find('\n', at);
  if (lf == std::string_view::npos) return false;
  size_t stop = lf;
  if (stop > at && input[stop - 1] == '\r') --stop;
  line = input.substr(at, stop - at);
  bare_cr = line.find('\r') != std::string_view::npos;
  end = lf + 1;
  return true;
}

bool known_method(std::string_view m) {
  for (std::string_view k : {"GET", "HEAD", "POST", "PUT", "DELETE", "OPTIONS", "PATCH", "TRACE"})
    if (m == k) return true;
  return false;
}

Progress parse_request_line(std::string_view line, RequestHead& head, FramingError& error) {
  const size_t sp1 = line.find(' ');
  const size_t sp2 = sp1 == std::string_view::npos ? sp1 : line.find(' ', sp1 + 1);
  if (sp2 == std::string_view::npos || line.find(' ', sp2 + 1) != std::string_view::npos) {
    error = bad_framing("the request line must be METHOD SP TARGET SP HTTP-VERSION");
    return Progress::refused;
  }
  head.method = std::string(line.substr(0, sp1));
  head.target = std::string(line.substr(sp1 + 1, sp2 - sp1 - 1));
  head.version = std::string(line.substr(sp2 + 1));
  if (head.method.empty() || !std::all_of(head.method.begin(), head.method.end(),
                                          [](char c) { return is_tchar(static_cast<unsigned char>(c)); })) {
    error = bad_framing("the method is not a token");
    return Progress::refused;
  }
  if (head.target.empty() || !std::all_of(head.target.begin(), head.target.end(), [](char c) {
        return static_cast<unsigned char>(c) > 0x20 && static_cast<unsigned char>(c) < 0x7F;
      })) {
    error = bad_framing("the request target holds a byte outside visible US-ASCII (percent-encode it)");
    return Progress::refused;
  }
  if (head.version != "HTTP/1.1" && head.version != "HTTP/1.0") {
    const bool http = head.version.rfind("HTTP/", 0) == 0;
    error = http ? refuse(505, "http-505", "HTTP version not supported",
                          "this server speaks HTTP/1.1 and HTTP/1.0")
                 : bad_framing("the request line does not end with an HTTP version");
    return Progress::refused;
  }
  if (!known_method(head.method)) {
    error = refuse(501, "http-501", "Method not implemented",
                   "this server does not implement " + head.method);
    return Progress::refused;
  }
  if (head.target[0] != '/' && head.target != "*") {
    error = bad_framing("the request target must be a path starting with /");
    return Progress::refused;
  }
  return Progress::complete;
}

// Content-Length: one value, or the same value repeated (RFC 9112 section 6.3
// item 5); differing values are refused, as request smuggling relies on them.
Progress read_content_length(std::string_view value, RequestHead& head, const FramingLimits& limits,
                             FramingError& error) {
  size_t start = 0;
  while (start <= value.size()) {
    size_t comma = value.find(',', start);
    if (comma == std::string_view::npos) comma = value.size();
    const std::string_view item = trim_blanks(value.substr(start, comma - start));
    start = comma + 1;
    if (item.empty() || !std::all_of(item.begin(), item.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      error = bad_framing("Content-Length must be a decimal number of bytes");
      return Progress::refused;
    }
    const std::string_view digits = item.substr(std::min(item.find_first_not_of('0'), item.size() - 1));
    size_t n = 0;
    const bool too_large = digits.size() > 15;
    if (!too_large)
      for (char c : digits) n = n * 10 + static_cast<size_t>(c - '0');
    if (too_large || n > limits.max_body_bytes) {
      error = refuse(413, "body-too-large", "The request body is larger than this service accepts",
                     "the body exceeds " + std::to_string(limits.max_body_bytes) + " bytes");
      return Progress::refused;
    }
    if (head.content_length && *head.content_length != n) {
      error = bad_framing("the request has two different Content-Length values");
      return Progress::refused;
    }
    head.content_length = n;
  }
  return Progress::complete;
}

Progress read_transfer_encoding(std::string_view value, RequestHead& head, FramingError& error) {
  if (ascii_lower(trim_blanks(value)) != "chunked" || head.chunked) {
    const bool ends_chunked = ascii_lower(value).find("chunked") != std::string::npos;
    error = ends_chunked ? bad_framing("chunked must be the only transfer coding, given once")
                         : refuse(501, "http-501", "Transfer coding not implemented",
                                  "only Transfer-Encoding: chunked is accepted");
    return Progress::refused;
  }
  head.chunked = true;
  return Progress::complete;
}

Progress read_headers(std::string_view input, size_t& at, const FramingLimits& limits, RequestHead& head,
                      FramingError& error) {
  size_t hosts = 0;
  for (;;) {
    std::string_view line;
    size_t end = 0;
    bool bare_cr = false;
    if (!next_line(input, at, line, end, bare_cr)) {
      if (input.size() > limits.max_head_bytes) {
        error = refuse(431, "http-431", "The request headers are too large",
                       "the request line and headers exceed " + std::to_string(limits.max_head_bytes) + " bytes");
        return Progress::refused;
      }
      return Progress::incomplete;
    }
    if (end > limits.max_head_bytes) {
      error = refuse(431, "http-431", "The request headers are too large",
                     "the request line and headers exceed " + std::to_string(limits.max_head_bytes) + " bytes");
      return Progress::refused;
    }
    at = end;
    if (bare_cr) {
      error = bad_framing("a header line holds a bare CR");
      return Progress::refused;
    }
    if (line.empty()) break;
    if (line.size() > limits.max_header_line_bytes) {
      error = bad_framing("a header field is longer than " + std::to_string(limits.max_header_line_bytes) + " bytes");
      return Progress::refused;
    }
    if (line[0] == ' ' || line[0] == '\t') {
      error = bad_framing("obsolete line folding is not accepted (RFC 9112 section 5.2)");
      return Progress::refused;
    }
    const size_t colon = line.find(':');
    const std::string_view name = line.substr(0, colon);
    if (colon == std::string_view::npos || name.empty() ||
        !std::all_of(name.begin(), name.end(), [](char c) { return is_tchar(static_cast<unsigned char>(c)); })) {
      error = bad_framing("a header line is not NAME: VALUE (no space before the colon)");
      return Progress::refused;
    }
    const std::string_view value = trim_blanks(line.substr(colon + 1));
    if (!std::all_of(value.begin(), value.end(), [](char c) { return is_field_char(static_cast<unsigned char>(c)); })) {
      error = bad_framing("the value of header " + std::string(name) + " holds a control character");
      return Progress::refused;
    }
    if (head.headers.size() >= limits.max_header_count) {
      error = refuse(431, "http-431", "The request headers are too large",
                     "more than " + std::to_string(limits.max_header_count) + " header fields");
      return Progress::refused;
    }
    const std::string key = ascii_lower(name);
    Progress p = Progress::complete;
    if (key == "content-length") p = read_content_length(value, head, limits, error);
    else if (key == "transfer-encoding") p = read_transfer_encoding(value, head, error);
    else if (key == "host") ++hosts;
    else if (key == "accept-encoding")
      head.accept_encoding += (head.accept_encoding.empty() ? "" : ", ") + std::string(value);
    else if (key == "expect") {
      if (ascii_lower(value) != "100-continue") {
        error = refuse(417, "http-417", "Expectation failed", "only Expect: 100-continue is understood");
        return Progress::refused;
      }
      head.expect_continue = true;
    }
    if (p == Progress::refused) return p;
    head.headers.emplace_back(std::string(name), std::string(value));
  }
  if (head.version == "HTTP/1.1" && hosts != 1) {
    error = bad_framing(hosts == 0 ? "an HTTP/1.1 request must have a Host header" : "the request has two Host headers");
    return Progress::refused;
  }
  if (head.chunked && head.content_length) {
    error = bad_framing("the request has both Transfer-Encoding and Content-Length");
    return Progress::refused;
  }
  if (head.chunked && head.version == "HTTP/1.0") {
    error = bad_framing("HTTP/1.0 has no chunked transfer coding");
    return Progress::refused;
  }
  return Progress::complete;
}

}  // namespace

std::string_view RequestHead::path() const {
  const std::string_view t(target);
  return t.substr(0, t.find('?'));
}

Progress parse_head(std::string_view input, const FramingLimits& limits, RequestHead& head, FramingError& error) {
  head = RequestHead{};
  size_t at = 0;
  // A server should ignore empty lines before the request line (RFC 9112 section 2.2).
  while (at < input.size() && (input[at] == '\r' || input[at] == '\n') && at < 64) ++at;
  std::string_view line;
  size_t end = 0;
  bool bare_cr = false;
  if (!next_line(input, at, line, end, bare_cr)) {
    if (input.size() - at > limits.max_request_line_bytes) {
      error = refuse(414, "http-414", "The request line is too long",
                     "the request line exceeds " + std::to_string(limits.max_request_line_bytes) + " bytes");
      return Progress::refused;
    }
    return Progress::incomplete;
  }
  if (line.size() > limits.max_request_line_bytes) {
    error = refuse(414, "http-414", "The request line is too long",
                   "the request line exceeds " + std::to_string(limits.max_request_line_bytes) + " bytes");
    return Progress::refused;
  }
  if (bare_cr) {
    error = bad_framing("the request line holds a bare CR");
    return Progress::refused;
  }
  if (parse_request_line(line, head, error) == Progress::refused) return Progress::refused;
  at = end;
  const Progress p = read_headers(input, at, limits, head, error);
  if (p == Progress::complete) head.head_bytes = at;
  return p;
}

Progress ChunkedDecoder::feed(std::string_view input, std::string& body, size_t& consumed, FramingError& error) {
  constexpr size_t max_line_bytes = 4096;
  size_t at = 0;
  const auto line_at = [&](std::string_view& line) {
    size_t end = 0;
    bool bare_cr = false;
    if (!next_line(input, at, line, end, bare_cr)) {
      if (input.size() - at > max_line_bytes) error = bad_framing("a chunk size or trailer line is too long");
      return false;
    }
    at = end;
    if (bare_cr || line.size() > max_line_bytes) {
      error = bad_framing("a chunk size or trailer line is malformed");
      return false;
    }
    return true;
  };
  while (state_ != State::done) {
    std::string_view line;
    if (state_ == State::size_line || state_ == State::trailer) {
      if (!line_at(line)) break;
      if (state_ == State::trailer) {
        if (line.empty()) state_ = State::done;
        continue;
      }
      const std::string_view size_text = trim_blanks(line.substr(0, line.find(';')));
      size_t size = 0;
      if (size_text.empty() || size_text.size() > 15 ||
          !std::all_of(size_text.begin(), size_text.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); })) {
        error = bad_framing("a chunk size is not a hexadecimal number");
        break;
      }
      for (char c : size_text) size = size * 16 + static_cast<size_t>(std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : (c | 0x20) - 'a' + 10);
      if (size > max_body_bytes_ || body.size() + size > max_body_bytes_) {
        error = refuse(413, "body-too-large", "The request body is larger than this service accepts",
                       "the body exceeds " + std::to_string(max_body_bytes_) + " bytes");
        break;
      }
      remaining_ = size;
      state_ = size == 0 ? State::trailer : State::data;
    } else if (state_ == State::data) {
      const size_t take = std::min(remaining_, input.size() - at);
      body.append(input.substr(at, take));
      at += take;
      remaining_ -= take;
      if (remaining_ > 0) break;
      state_ = State::data_end;
    } else {  // data_end: the CRLF after a chunk's data
      if (!line_at(line)) break;
      if (!line.empty()) {
        error = bad_framing("a chunk's data is longer than its size");
        break;
      }
      state_ = State::size_line;
    }
  }
  consumed = at;
  if (!error.type.empty()) return Progress::refused;
  return state_ == State::done ? Progress::complete : Progress::incomplete;
}

RequestAssembler::Step RequestAssembler::step(std::string& in, FramingError& error) {
  if (!in_body_) {
    if (in.empty()) return Step::need_more;
    const Progress p = parse_head(in, limits_, head_, error);
    if (p == Progress::incomplete) return Step::need_more;
    if (p == Progress::refused) return Step::refused;
    in.erase(0, head_.head_bytes);
    in_body_ = true;
    body_.clear();
    received_ = 0;
    if (head_.chunked) chunked_.emplace(limits_.max_body_bytes);
    else chunked_.reset();
    return Step::head_ready;
  }
  if (chunked_) {
    size_t consumed = 0;
    const Progress p = chunked_->feed(in, body_, consumed, error);
    in.erase(0, consumed);
    received_ += consumed;
    if (p == Progress::refused) return Step::refused;
    if (p == Progress::incomplete) return Step::need_more;
  } else {
    const size_t declared = head_.content_length.value_or(0);
    const size_t take = std::min(declared - body_.size(), in.size());
    body_.append(in, 0, take);
    in.erase(0, take);
    received_ += take;
    if (body_.size() < declared) return Step::need_more;
  }
  return Step::request_ready;
}

FramedRequest RequestAssembler::take() {
  FramedRequest request;
  request.body = std::move(body_);
  request.head = std::move(head_);
  head_ = RequestHead{};
  body_ = std::string();
  in_body_ = false;
  chunked_.reset();
  received_ = 0;
  return request;
}

}  // namespace milstol::server
