#pragma once
// Files compiled into the binary (the OpenAPI document and the web page), so
// the server needs nothing beside it at run time.
#include <cstddef>
#include <span>

namespace milstol::server {

struct EmbeddedFile {
  const char* path;  // as served, "/index.html" is also "/"
  const char* content_type;
  const char* data;
  std::size_t size;
};

std::span<const EmbeddedFile> embedded_files();

}  // namespace milstol::server
