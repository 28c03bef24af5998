#pragma once
// A client connection that sends exactly the bytes a test gives it, as
// slowly as the test likes, and reads the answer as it comes.
#include <string>

namespace milstol::testing_support {

class RawConnection {
 public:
  explicit RawConnection(int port);
  ~RawConnection();
  RawConnection(const RawConnection&) = delete;
  RawConnection& operator=(const RawConnection&) = delete;

  bool connected() const { return fd_ >= 0; }
  // False when the server has closed the connection (or reset it).
  bool send(const std::string& bytes);
  // One response: its status (0 when none came within `timeout_ms` or the
  // connection closed first); its head and body are kept.
  int read_response(int timeout_ms = 5000);
  const std::string& head() const { return head_; }
  const std::string& body() const { return body_; }
  // True when the server closes the connection within `timeout_ms`.
  bool closed_within(int timeout_ms);

 private:
  bool fill(int timeout_ms);
  int fd_ = -1;
  std::string buffer_, head_, body_;
};

}  // namespace milstol::testing_support
