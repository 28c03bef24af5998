// milstol-slow-clients: many clients that send a request as slowly as they
// can (a header line or a body byte at a time), and meanwhile one fast client
// that times its requests. Prints the fast client's latencies; exits 1 when
// one of them failed or took longer than --max-ms.
//
//   milstol-slow-clients --port 8080 [--host 127.0.0.1] [--slow 200]
//       [--drip-ms 1000] [--seconds 10] [--max-ms 100] [--path /healthz]
//       [--post FILE]   (the fast client POSTs FILE as JSON instead of GET)
//       [--slow-from 127.0.0.2]  (the slow clients' source address: one
//                                 attacker, apart from the fast client)
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  std::string host = "127.0.0.1";
  int port = 8080;
  int slow = 200;
  int drip_ms = 1000;
  int seconds = 10;
  double max_ms = 100;
  std::string path = "/healthz";
  std::string post_file;
  std::string slow_from;
};

int connect_to(const Options& o, const std::string& source = {}) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (!source.empty()) {
    sockaddr_in local{};
    local.sin_family = AF_INET;
    inet_pton(AF_INET, source.c_str(), &local.sin_addr);
    if (::bind(fd, reinterpret_cast<sockaddr*>(&local), sizeof local) != 0) {
      ::close(fd);
      return -1;
    }
  }
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(o.port));
  inet_pton(AF_INET, o.host.c_str(), &addr.sin_addr);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

bool send_all(int fd, const std::string& bytes) {
  size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return false;
    sent += static_cast<size_t>(n);
  }
  return true;
}

// One request on a new connection; its status, 0 on failure or timeout.
int timed_request(const Options& o, const std::string& request, double& ms) {
  const auto start = Clock::now();
  const int fd = connect_to(o);
  int status = 0;
  if (fd >= 0 && send_all(fd, request)) {
    std::string in;
    char chunk[65536];
    const auto deadline = start + std::chrono::seconds(10);
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
      pollfd p{fd, POLLIN, 0};
      if (left <= 0 || ::poll(&p, 1, static_cast<int>(left)) <= 0) break;
      const ssize_t n = ::recv(fd, chunk, sizeof chunk, 0);
      if (n <= 0) break;
      in.append(chunk, static_cast<size_t>(n));
      if (in.find("\r\n\r\n") != std::string::npos) {  // the answer's head is enough
        if (in.rfind("HTTP/1.1 ", 0) == 0) status = std::atoi(in.c_str() + 9);
        break;
      }
    }
  }
  if (fd >= 0) ::close(fd);
  ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--host") o.host = v;
    else if (k == "--port") o.port = std::stoi(v);
    else if (k == "--slow") o.slow = std::stoi(v);
    else if (k == "--drip-ms") o.drip_ms = std::stoi(v);
    else if (k == "--seconds") o.seconds = std::stoi(v);
    else if (k == "--max-ms") o.max_ms = std::stod(v);
    else if (k == "--path") o.path = v;
    else if (k == "--post") o.post_file = v;
    else if (k == "--slow-from") o.slow_from = v;
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  std::string fast = "GET " + o.path + " HTTP/1.1\r\nHost: slow-clients\r\nConnection: close\r\n\r\n";
  if (!o.post_file.empty()) {
    std::ifstream in(o.post_file);
    const std::string body(std::istreambuf_iterator<char>(in), {});
    fast = "POST " + o.path + " HTTP/1.1\r\nHost: slow-clients\r\nConnection: close\r\nContent-Type: application/json\r\n"
           "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  }

  // Half drip their headers a line at a time, half a declared body a byte at a time.
  std::vector<int> slow;
  for (int i = 0; i < o.slow; ++i) {
    const int fd = connect_to(o, o.slow_from);
    if (fd < 0) continue;
    send_all(fd, i % 2 ? "POST /v1/takeoff HTTP/1.1\r\nHost: s\r\n"
                       : "POST /v1/takeoff HTTP/1.1\r\nHost: s\r\nContent-Type: application/json\r\n"
                         "Content-Length: 100000\r\n\r\n{");
    slow.push_back(fd);
  }
  std::printf("slow clients: %zu connected of %d, each sending a header line or a body byte every %d ms\n", slow.size(),
              o.slow, o.drip_ms);
  const auto end = Clock::now() + std::chrono::seconds(o.seconds);
  // A slow client stops when the server answers it (408) or closes on it.
  int answered_408 = 0, closed_by_server = 0;
  std::thread drip([&] {
    while (Clock::now() < end) {
      for (size_t i = 0; i < slow.size(); ++i) {
        if (slow[i] < 0) continue;
        pollfd p{slow[i], POLLIN, 0};
        if (::poll(&p, 1, 0) > 0) {
          char head[16] = {0};
          const ssize_t n = ::recv(slow[i], head, sizeof head - 1, 0);
          if (n > 0 && std::strncmp(head, "HTTP/1.1 408", 12) == 0) ++answered_408;
          else ++closed_by_server;
          ::close(slow[i]);
          slow[i] = -1;
          continue;
        }
        if (!send_all(slow[i], i % 2 ? "X-Drip: 1\r\n" : " ")) {
          ++closed_by_server;
          ::close(slow[i]);
          slow[i] = -1;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(o.drip_ms));
    }
  });
  std::vector<double> latencies_ms;
  int failures = 0;
  while (Clock::now() < end) {
    double ms = 0;
    const int status = timed_request(o, fast, ms);
    if (status < 200 || status >= 300) ++failures;
    latencies_ms.push_back(ms);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  drip.join();
  const size_t still_open = std::count_if(slow.begin(), slow.end(), [](int fd) { return fd >= 0; });
  for (int fd : slow)
    if (fd >= 0) ::close(fd);
  std::sort(latencies_ms.begin(), latencies_ms.end());
  const auto at = [&](double q) {
    return latencies_ms.empty() ? 0.0 : latencies_ms[static_cast<size_t>(q * static_cast<double>(latencies_ms.size() - 1))];
  };
  std::printf("fast client: %zu requests to %s, %d failed; latency p50 %.2f ms, p99 %.2f ms, max %.2f ms\n",
              latencies_ms.size(), o.path.c_str(), failures, at(0.5), at(0.99), at(1.0));
  std::printf("slow clients: %d answered 408 by the server, %d closed by it otherwise, %zu still open at the end\n",
              answered_408, closed_by_server, still_open);
  const bool ok = failures == 0 && !latencies_ms.empty() && at(1.0) <= o.max_ms;
  std::printf("%s: every fast request %s within %.0f ms\n", ok ? "PASS" : "FAIL", ok ? "answered" : "NOT answered",
              o.max_ms);
  return ok ? 0 : 1;
}
