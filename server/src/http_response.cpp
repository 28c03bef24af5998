#include "http_response.hpp"

#include <charconv>

#include "text_lists.hpp"

namespace milstol::server {
namespace {

// RFC 9110 section 8.6: no Content-Length in a 1xx or 204 response; a 304
// has no body, and its length would be that of the 200 it stands for.
bool has_content_length(int status) { return status >= 200 && status != 204 && status != 304; }

}  // namespace

void HttpResponse::set_header(std::string_view name, std::string value) {
  for (auto& [key, old] : headers)
    if (equal_without_case(key, name)) {
      old = std::move(value);
      return;
    }
  headers.emplace_back(std::string(name), std::move(value));
}

void HttpResponse::set_body(std::string text, std::string_view content_type) {
  body = std::move(text);
  shared_body.reset();
  set_header("Content-Type", std::string(content_type));
}

const char* reason_phrase(int status) {
  switch (status) {
    case 200: return "OK";
    case 201: return "Created";
    case 204: return "No Content";
    case 304: return "Not Modified";
    case 400: return "Bad Request";
    case 404: return "Not Found";
    case 405: return "Method Not Allowed";
    case 408: return "Request Timeout";
    case 413: return "Content Too Large";
    case 414: return "URI Too Long";
    case 415: return "Unsupported Media Type";
    case 417: return "Expectation Failed";
    case 422: return "Unprocessable Content";
    case 429: return "Too Many Requests";
    case 431: return "Request Header Fields Too Large";
    case 500: return "Internal Server Error";
    case 501: return "Not Implemented";
    case 503: return "Service Unavailable";
    case 504: return "Gateway Timeout";
    case 505: return "HTTP Version Not Supported";
    case 507: return "Insufficient Storage";
    default: return status < 400 ? "OK" : status < 500 ? "Client Error" : "Server Error";
  }
}

void append_response(std::string& out, const HttpResponse& response, bool head_only,
                     std::string_view connection_headers) {
  const std::string_view body = response.body_text();
  char number[24];
  const auto append_number = [&](size_t n) {
    const auto end = std::to_chars(number, number + sizeof number, n).ptr;
    out.append(number, static_cast<size_t>(end - number));
  };
  size_t head_bytes = 64 + connection_headers.size();
  for (const auto& [name, value] : response.headers) head_bytes += name.size() + value.size() + 4;
  out.reserve(out.size() + head_bytes + (head_only ? 0 : body.size()));
  out += "HTTP/1.1 ";
  append_number(static_cast<size_t>(response.status));
  out += ' ';
  out += reason_phrase(response.status);
  out += "\r\n";
  for (const auto& [name, value] : response.headers) {
    out += name;
    out += ": ";
    out += value;
    out += "\r\n";
  }
  if (has_content_length(response.status)) {
    out += "Content-Length: ";
    append_number(body.size());
    out += "\r\n";
  }
  out += connection_headers;
  out += "\r\n";
  if (!head_only && has_content_length(response.status)) out += body;
}

}  // namespace milstol::server
