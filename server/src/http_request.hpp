#pragma once
// One request as the routes see it: the framed request's method, headers and
// body, with its path and query decoded once (RFC 3986 percent-decoding; a
// '+' in the query is a space, as HTML forms send it).
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "request_framing.hpp"

namespace milstol::server {

// Decodes %XX sequences; a '%' not followed by two hex digits stays as it is.
std::string percent_decode(std::string_view text, bool plus_is_space);

class HttpRequest {
 public:
  explicit HttpRequest(const FramedRequest& framed);

  const std::string& method() const { return framed_.head.method; }
  const std::string& target() const { return framed_.head.target; }  // as sent
  const std::string& path() const { return path_; }                  // decoded, no query
  std::string_view body() const { return framed_.body; }
  const std::vector<std::pair<std::string, std::string>>& headers() const { return framed_.head.headers; }
  const std::vector<std::pair<std::string, std::string>>& params() const { return params_; }

  // The first header of that name (names compare without case), or "".
  std::string header(std::string_view name) const;
  bool has_header(std::string_view name) const;
  // The first query parameter of that name, or "".
  std::string param(std::string_view name) const;
  bool has_param(std::string_view name) const;
  // Whether the connection closes after this request: "Connection: close",
  // or HTTP/1.0 without "Connection: keep-alive".
  bool closes_connection() const;
  bool http_1_0() const { return framed_.head.version == "HTTP/1.0"; }

 private:
  const FramedRequest& framed_;
  std::string path_;
  std::vector<std::pair<std::string, std::string>> params_;
};

}  // namespace milstol::server
