#pragma once
// Starts the real milstol-server binary on a free port for a test, reads its
// log, and stops it with a signal.
#include <httplib.h>

#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace milstol::testing_support {

class ServerProcess {
 public:
  explicit ServerProcess(std::vector<std::string> extra_args = {});
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  int port() const { return port_; }
  int pid() const { return pid_; }
  // The server's resident memory now and at its peak (/proc: VmRSS, VmHWM), in KiB.
  long resident_kib() const;
  long peak_resident_kib() const;
  httplib::Client client() const;
  // Sends `signal` and waits; returns the exit code (or 128 + signal).
  int stop(int signal = 15);
  void send_signal(int signal) const;
  std::string log() const;

 private:
  int pid_ = -1;
  int port_ = -1;
  int output_fd_ = -1;
  std::thread reader_;
  mutable std::mutex log_mutex_;
  std::string log_;
  bool stopped_ = false;
  int exit_code_ = -1;
};

}  // namespace milstol::testing_support
