#pragma once
// One HTTP/1.1 response as a worker builds it, and its bytes on the wire
// (RFC 9112 section 4 and RFC 9110 section 8.6): the status line, the
// headers in the order set, Content-Length, how the connection goes on,
// and the body (none for HEAD, though its length is the GET's).
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace milstol::server {

struct HttpResponse {
  int status = 200;
  std::vector<std::pair<std::string, std::string>> headers;  // Content-Type among them, when there is a body
  std::string body;
  std::shared_ptr<const std::string> shared_body;  // instead of `body`: a compressed answer the cache holds

  // Sets a header, replacing one of the same name.
  void set_header(std::string_view name, std::string value);
  void set_body(std::string text, std::string_view content_type);
  std::string_view body_text() const { return shared_body ? std::string_view(*shared_body) : std::string_view(body); }
};

const char* reason_phrase(int status);

// Appends the response to `out`. `connection_headers` is the text of the
// headers saying whether the connection stays open, each ending in CRLF.
void append_response(std::string& out, const HttpResponse& response, bool head_only,
                     std::string_view connection_headers);

}  // namespace milstol::server
