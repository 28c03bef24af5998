#include "server_process.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <regex>
#include <stdexcept>

namespace milstol::testing_support {

ServerProcess::ServerProcess(std::vector<std::string> extra_args) {
  // A server that closes a connection mid-upload must fail the request, not the test.
  signal(SIGPIPE, SIG_IGN);
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) throw std::runtime_error("pipe failed");
  std::vector<std::string> args = {MILSTOL_SERVER_BINARY, "--port", "0", "--host", "127.0.0.1"};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    dup2(pipe_fds[1], STDOUT_FILENO);
    dup2(pipe_fds[1], STDERR_FILENO);
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(pipe_fds[1]);
  output_fd_ = pipe_fds[0];
  reader_ = std::thread([this] {
    char buffer[4096];
    for (;;) {
      const ssize_t n = read(output_fd_, buffer, sizeof buffer);
      if (n <= 0) break;
      std::lock_guard lock(log_mutex_);
      log_.append(buffer, static_cast<size_t>(n));
    }
  });
  const std::regex listening(R"re("event":"listening".*"port":([0-9]+))re");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < deadline) {
    {
      std::lock_guard lock(log_mutex_);
      std::smatch m;
      if (std::regex_search(log_, m, listening)) {
        port_ = std::stoi(m[1]);
        break;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (port_ < 0) {
    stop(SIGKILL);
    throw std::runtime_error("server did not start: " + log());
  }
}

ServerProcess::~ServerProcess() {
  if (!stopped_) stop(SIGTERM);
}

httplib::Client ServerProcess::client() const {
  httplib::Client c("127.0.0.1", port_);
  c.set_connection_timeout(5);
  c.set_read_timeout(60);
  return c;
}

void ServerProcess::send_signal(int signal) const { kill(pid_, signal); }

int ServerProcess::stop(int signal) {
  if (stopped_) return exit_code_;
  kill(pid_, signal);
  int status = 0;
  waitpid(pid_, &status, 0);
  stopped_ = true;
  if (reader_.joinable()) reader_.join();
  close(output_fd_);
  exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return exit_code_;
}

namespace {

long proc_status_kib(int pid, const std::string& field) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field + ":", 0) == 0) return std::stol(line.substr(field.size() + 1));
  return -1;
}

}  // namespace

long ServerProcess::resident_kib() const { return proc_status_kib(pid_, "VmRSS"); }
long ServerProcess::peak_resident_kib() const { return proc_status_kib(pid_, "VmHWM"); }

std::string ServerProcess::log() const {
  std::lock_guard lock(log_mutex_);
  return log_;
}

}  // namespace milstol::testing_support
