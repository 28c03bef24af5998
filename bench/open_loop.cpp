// milstol-open-loop: an open-loop load on a running server. Requests are due
// at a constant rate whatever the answers do (request k at t0 + k / rate),
// and each latency is counted from when its request was due, so a slow
// answer delays the requests queued behind it in the figures too (no
// coordinated omission, as in wrk2). A closed-loop tool (wrk) measures
// capacity; this measures latency at a given load.
//
//   milstol-open-loop --port P --rate R [--seconds 20] [--connections 64]
//       [--path /v1/takeoff] [--body FILE] [--distinct]
//
// --distinct makes every body different (the weight_lb in FILE is replaced by
// a new one each time), so that no answer comes from the result cache.
// Prints the achieved rate, the latency percentiles and the errors.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/epoll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  int port = 8080;
  double rate = 1000;
  int seconds = 20;
  int connections = 64;
  std::string path = "/v1/takeoff";
  std::string body_file;
  bool distinct = false;
};

struct Connection {
  int fd = -1;
  bool busy = false;
  Clock::time_point due;  // of the request in flight
  std::string out, in;
  size_t sent = 0;
};

int open_connection(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  const int yes = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
  fcntl(fd, F_SETFL, fcntl(fd, F_GETFL, 0) | O_NONBLOCK);
  return fd;
}

// The length of the whole response at the start of `in`, or 0 when incomplete.
size_t response_length(const std::string& in) {
  const size_t head = in.find("\r\n\r\n");
  if (head == std::string::npos) return 0;
  size_t length = 0;
  const size_t at = in.find("Content-Length: ");
  if (at != std::string::npos && at < head) length = std::stoul(in.substr(at + 16));
  return in.size() >= head + 4 + length ? head + 4 + length : 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--distinct") {
      o.distinct = true;
      continue;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "%s needs a value\n", k.c_str());
      return 2;
    }
    const std::string v = argv[++i];
    if (k == "--port") o.port = std::stoi(v);
    else if (k == "--rate") o.rate = std::stod(v);
    else if (k == "--seconds") o.seconds = std::stoi(v);
    else if (k == "--connections") o.connections = std::stoi(v);
    else if (k == "--path") o.path = v;
    else if (k == "--body") o.body_file = v;
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  std::string body;
  if (!o.body_file.empty()) {
    std::ifstream in(o.body_file);
    body.assign(std::istreambuf_iterator<char>(in), {});
  }
  const size_t weight_at = body.find("\"weight_lb\"");
  if (o.distinct && weight_at == std::string::npos) {
    std::fprintf(stderr, "--distinct needs a body with \"weight_lb\"\n");
    return 2;
  }
  const auto request_text = [&](unsigned long k) {
    std::string b = body;
    if (o.distinct) {  // 100,000 lb and up in steps of 1/64 lb: a new case every time
      const size_t colon = b.find(':', weight_at), end = b.find_first_of(",}", colon);
      char weight[32];
      std::snprintf(weight, sizeof weight, "%.6f", 100000.0 + static_cast<double>(k) / 64.0);
      b.replace(colon + 1, end - colon - 1, weight);
    }
    const std::string method = body.empty() ? "GET" : "POST";
    std::string r = method + " " + o.path + " HTTP/1.1\r\nHost: open-loop\r\n";
    if (!body.empty()) r += "Content-Type: application/json\r\nContent-Length: " + std::to_string(b.size()) + "\r\n";
    return r + "\r\n" + b;
  };

  const int epoll_fd = epoll_create1(0);
  std::vector<Connection> connections(static_cast<size_t>(o.connections));
  for (size_t i = 0; i < connections.size(); ++i) {
    connections[i].fd = open_connection(o.port);
    if (connections[i].fd < 0) {
      std::fprintf(stderr, "cannot connect to port %d\n", o.port);
      return 1;
    }
    epoll_event e{};
    e.events = EPOLLIN;
    e.data.u64 = i;
    epoll_ctl(epoll_fd, EPOLL_CTL_ADD, connections[i].fd, &e);
  }

  std::vector<double> latencies_ms;
  std::deque<Clock::time_point> waiting;  // due, no idle connection yet
  unsigned long scheduled = 0, sent_requests = 0, errors = 0;
  const auto start = Clock::now();
  const auto end = start + std::chrono::seconds(o.seconds);
  const auto due_of = [&](unsigned long k) {
    return start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(k / o.rate));
  };
  const auto send_on = [&](Connection& c, Clock::time_point due) {
    c.busy = true;
    c.due = due;
    c.out = request_text(sent_requests++);
    c.sent = 0;
    const ssize_t n = ::send(c.fd, c.out.data(), c.out.size(), MSG_NOSIGNAL);
    if (n > 0) c.sent = static_cast<size_t>(n);
  };
  std::vector<epoll_event> events(256);
  size_t next_idle = 0;
  for (;;) {
    const auto now = Clock::now();
    while (now < end && due_of(scheduled) <= now) waiting.push_back(due_of(scheduled++));
    while (!waiting.empty()) {
      Connection* idle = nullptr;
      for (size_t n = 0; n < connections.size() && !idle; ++n) {
        Connection& c = connections[(next_idle + n) % connections.size()];
        if (!c.busy) idle = &c, next_idle = (next_idle + n + 1) % connections.size();
      }
      if (!idle) break;
      send_on(*idle, waiting.front());
      waiting.pop_front();
    }
    const bool in_flight = std::any_of(connections.begin(), connections.end(), [](const Connection& c) { return c.busy; });
    if (now >= end && waiting.empty() && !in_flight) break;
    const auto next = now >= end ? now + std::chrono::milliseconds(10) : due_of(scheduled);
    // Sleep to the next due time to the microsecond: a millisecond timeout
    // rounds a 0.25 ms gap down to 0, and the generator would spin a whole
    // core that the server needs.
    const long long wait_ns = std::max<long long>(
        0, std::chrono::duration_cast<std::chrono::nanoseconds>(next - Clock::now()).count());
    const timespec timeout{static_cast<time_t>(wait_ns / 1000000000), static_cast<long>(wait_ns % 1000000000)};
    const int n = epoll_pwait2(epoll_fd, events.data(), static_cast<int>(events.size()), &timeout, nullptr);
    for (int i = 0; i < n; ++i) {
      Connection& c = connections[events[static_cast<size_t>(i)].data.u64];
      char chunk[65536];
      const ssize_t got = ::recv(c.fd, chunk, sizeof chunk, 0);
      if (got <= 0) {
        ++errors;
        c.busy = false;
        continue;
      }
      c.in.append(chunk, static_cast<size_t>(got));
      const size_t length = response_length(c.in);
      if (!length) continue;
      if (c.in.rfind("HTTP/1.1 200", 0) != 0) ++errors;
      latencies_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - c.due).count());
      c.in.erase(0, length);
      c.busy = false;
    }
    for (Connection& c : connections)  // the rest of a large request
      if (c.busy && c.sent < c.out.size()) {
        const ssize_t n2 = ::send(c.fd, c.out.data() + c.sent, c.out.size() - c.sent, MSG_NOSIGNAL);
        if (n2 > 0) c.sent += static_cast<size_t>(n2);
      }
  }
  const double took_s = std::chrono::duration<double>(Clock::now() - start).count();
  std::sort(latencies_ms.begin(), latencies_ms.end());
  const auto at = [&](double q) {
    return latencies_ms.empty() ? 0.0
                                : latencies_ms[std::min(latencies_ms.size() - 1,
                                                        static_cast<size_t>(q * static_cast<double>(latencies_ms.size())))];
  };
  std::printf("open loop: %.0f req/s asked for %d s on %d connections%s; %zu answered (%.0f req/s), %lu errors\n",
              o.rate, o.seconds, o.connections, o.distinct ? ", every body distinct" : "", latencies_ms.size(),
              static_cast<double>(latencies_ms.size()) / took_s, errors);
  std::printf("latency from the due time: p50 %.2f ms, p90 %.2f ms, p99 %.2f ms, p99.9 %.2f ms, max %.2f ms\n",
              at(0.5), at(0.9), at(0.99), at(0.999), latencies_ms.empty() ? 0.0 : latencies_ms.back());
  return errors ? 1 : 0;
}
