#pragma once
// The httplib::Stream a worker hands to cpp-httplib: it reads one whole,
// already framed request from memory and collects the response in memory,
// so that no worker ever waits on a client's socket.
#include <httplib.h>

#include <string>
#include <string_view>

namespace milstol::server {

class BufferedStream final : public httplib::Stream {
 public:
  BufferedStream(std::string_view request, std::string& response, std::string remote_ip, int remote_port)
      : request_(request), response_(response), remote_ip_(std::move(remote_ip)), remote_port_(remote_port) {}

  bool is_readable() const override { return read_ < request_.size(); }
  bool is_writable() const override { return true; }
  ssize_t read(char* ptr, size_t size) override {
    const size_t n = std::min(size, request_.size() - read_);
    request_.copy(ptr, n, read_);
    read_ += n;
    return static_cast<ssize_t>(n);
  }
  ssize_t write(const char* ptr, size_t size) override {
    response_.append(ptr, size);
    return static_cast<ssize_t>(size);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    ip = remote_ip_;
    port = remote_port_;
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    ip = "";
    port = 0;
  }
  // cpp-httplib only compares this with FD_SETSIZE (a select() limit this
  // server does not have: the front polls with epoll); its own in-memory
  // stream answers 0 as well.
  socket_t socket() const override { return 0; }

 private:
  std::string_view request_;
  size_t read_ = 0;
  std::string& response_;
  std::string remote_ip_;
  int remote_port_;
};

}  // namespace milstol::server
