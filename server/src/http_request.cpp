#include "http_request.hpp"

#include <algorithm>

#include "text_lists.hpp"

namespace milstol::server {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if ((c | 0x20) >= 'a' && (c | 0x20) <= 'f') return (c | 0x20) - 'a' + 10;
  return -1;
}

// Whether a comma-separated header value lists `token` (without case).
bool lists_token(std::string_view value, std::string_view token) {
  bool listed = false;
  for_each_piece(value, ',', [&](std::string_view item) {
    while (!item.empty() && (item.front() == ' ' || item.front() == '\t')) item.remove_prefix(1);
    while (!item.empty() && (item.back() == ' ' || item.back() == '\t')) item.remove_suffix(1);
    listed = listed || equal_without_case(item, token);
  });
  return listed;
}

}  // namespace

std::string percent_decode(std::string_view text, bool plus_is_space) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '%' && i + 2 < text.size()) {
      const int high = hex_value(text[i + 1]), low = hex_value(text[i + 2]);
      if (high >= 0 && low >= 0) {
        out.push_back(static_cast<char>(high * 16 + low));
        i += 2;
        continue;
      }
    }
    out.push_back(plus_is_space && c == '+' ? ' ' : c);
  }
  return out;
}

HttpRequest::HttpRequest(const FramedRequest& framed) : framed_(framed) {
  const std::string_view target(framed.head.target);
  const size_t question = target.find('?');
  path_ = percent_decode(target.substr(0, question), false);
  if (question == std::string_view::npos) return;
  for_each_piece(target.substr(question + 1), '&', [&](std::string_view item) {
    if (item.empty()) return;
    const size_t equals = item.find('=');
    params_.emplace_back(percent_decode(item.substr(0, equals), true),
                         equals == std::string_view::npos ? std::string() : percent_decode(item.substr(equals + 1), true));
  });
}

std::string HttpRequest::header(std::string_view name) const {
  for (const auto& [key, value] : framed_.head.headers)
    if (equal_without_case(key, name)) return value;
  return {};
}

bool HttpRequest::has_header(std::string_view name) const {
  return std::any_of(framed_.head.headers.begin(), framed_.head.headers.end(),
                     [&](const auto& h) { return equal_without_case(h.first, name); });
}

std::string HttpRequest::param(std::string_view name) const {
  for (const auto& [key, value] : params_)
    if (key == name) return value;
  return {};
}

bool HttpRequest::has_param(std::string_view name) const {
  return std::any_of(params_.begin(), params_.end(), [&](const auto& p) { return p.first == name; });
}

bool HttpRequest::closes_connection() const {
  bool close = false, keep_alive = false;
  for (const auto& [key, value] : framed_.head.headers)
    if (equal_without_case(key, "Connection")) {
      close = close || lists_token(value, "close");
      keep_alive = keep_alive || lists_token(value, "keep-alive");
    }
  return close || (http_1_0() && !keep_alive);
}

}  // namespace milstol::server
