#include "connection_front.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <malloc.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <optional>

namespace milstol::server {
namespace {

using Clock = std::chrono::steady_clock;

constexpr size_t read_chunk_bytes = 65536;
constexpr auto scan_interval = std::chrono::milliseconds(100);
constexpr auto linger_time = std::chrono::seconds(2);  // after the last answer: read and discard, then close
// After this many body bytes have come and gone, an idle moment gives the
// freed memory back to the system (the JSON of large bodies is spread over
// the workers' malloc arenas, which glibc otherwise keeps).
constexpr size_t trim_after_body_bytes = 8u << 20;
constexpr uint64_t listen_id = 1, wake_id = 2;  // epoll tags; connections count from 16

FramingError front_error(int status, const char* type, const char* title, std::string detail) {
  return {status, type, title, std::move(detail)};
}

void set_nonblocking(int fd) { fcntl(fd, F_SETFL, fcntl(fd, F_GETFL, 0) | O_NONBLOCK); }

void peer_of(int fd, std::string& ip, int& port) {
  sockaddr_storage addr{};
  socklen_t length = sizeof addr;
  if (getpeername(fd, reinterpret_cast<sockaddr*>(&addr), &length) != 0) return;
  char text[INET6_ADDRSTRLEN] = {0};
  if (addr.ss_family == AF_INET) {
    const auto* a = reinterpret_cast<const sockaddr_in*>(&addr);
    inet_ntop(AF_INET, &a->sin_addr, text, sizeof text);
    port = ntohs(a->sin_port);
  } else if (addr.ss_family == AF_INET6) {
    const auto* a = reinterpret_cast<const sockaddr_in6*>(&addr);
    inet_ntop(AF_INET6, &a->sin6_addr, text, sizeof text);
    port = ntohs(a->sin6_port);
  }
  ip = text;
}

// Sends what it can without blocking; false when the connection is broken.
bool send_some(int fd, const std::string& out, size_t& sent) {
  while (sent < out.size()) {
    const ssize_t n = ::send(fd, out.data() + sent, out.size() - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      sent += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    return n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK);
  }
  return true;
}

}  // namespace

struct ConnectionFront::Connection {
  explicit Connection(const FramingLimits& limits) : request(limits) {}
  enum class Phase { idle, head, body, busy, writing, draining };
  uint64_t id = 0;  // what epoll reports: a descriptor number can be reused, an id cannot
  int fd = -1;
  std::string remote_ip;
  int remote_port = 0;
  Phase phase = Phase::idle;
  std::string in;  // received and not yet consumed
  std::string out;
  size_t out_sent = 0;
  RequestAssembler request;
  size_t reserved = 0;  // body bytes held in the front's budget
  size_t requests = 0;
  size_t drained = 0;
  bool close_after_write = false;
  bool linger = false;
  Clock::time_point since;     // the phase's start
  Clock::time_point deadline;  // for writing and draining
};

ConnectionFront::ConnectionFront(const FrontConfig& config, RequestHandler& handler)
    : config_(config), handler_(handler) {
  epoll_fd_ = epoll_create1(EPOLL_CLOEXEC);
  wake_fd_ = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  epoll_event e{};
  e.events = EPOLLIN;
  e.data.u64 = wake_id;
  epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, wake_fd_, &e);
  for (unsigned i = 0; i < std::max(1u, config_.workers); ++i) workers_.emplace_back([this] { worker_loop(0); });
  for (unsigned i = 0; i < std::max(1u, config_.grid_workers); ++i) workers_.emplace_back([this] { worker_loop(1); });
}

ConnectionFront::~ConnectionFront() {
  {
    std::lock_guard lock(jobs_mutex_);
    workers_stop_ = true;
  }
  for (std::condition_variable& ready : jobs_ready_) ready.notify_all();
  for (std::thread& t : workers_) t.join();
  for (auto& [id, c] : connections_) ::close(c->fd);
  ::close(wake_fd_);
  ::close(epoll_fd_);
}

FrontStats ConnectionFront::stats() const {
  return {connection_count_.load(), dispatched_.load(), body_bytes_in_flight_.load()};
}

void ConnectionFront::stop() {
  stopping_ = true;
  const uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = ::write(wake_fd_, &one, sizeof one);
}

void ConnectionFront::run(int listen_fd) {
  listen_fd_ = listen_fd;
  set_nonblocking(listen_fd_);
  epoll_event e{};
  e.events = EPOLLIN;
  e.data.u64 = listen_id;
  epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, listen_fd_, &e);
  bool listening = true;
  auto next_scan = Clock::now() + scan_interval;
  std::vector<epoll_event> events(256);
  for (;;) {
    if (stopping_ && listening) {
      epoll_ctl(epoll_fd_, EPOLL_CTL_DEL, listen_fd_, nullptr);
      listening = false;
      // Idle keep-alive connections close now; the others after their request.
      std::vector<Connection*> idle;
      for (auto& [id, c] : connections_)
        if (c->phase == Connection::Phase::idle) idle.push_back(c.get());
      for (Connection* c : idle) close_connection(*c);
    }
    if (!listening && connections_.empty()) break;
    auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(next_scan - Clock::now()).count();
    loop_waiting_ = true;
    {
      std::lock_guard lock(done_mutex_);
      if (!done_.empty()) wait = 0;
    }
    const int n = epoll_wait(epoll_fd_, events.data(), static_cast<int>(events.size()),
                             static_cast<int>(std::max<long long>(0, wait)));
    loop_waiting_ = false;
    for (int i = 0; i < n; ++i) {
      const uint64_t id = events[static_cast<size_t>(i)].data.u64;
      const uint32_t what = events[static_cast<size_t>(i)].events;
      if (id == listen_id) {
        if (listening) accept_all();
      } else if (id == wake_id) {
        uint64_t count = 0;
        [[maybe_unused]] const ssize_t r = ::read(wake_fd_, &count, sizeof count);
      } else {
        const auto it = connections_.find(id);
        if (it == connections_.end()) continue;  // closed earlier in this batch
        if (what & EPOLLOUT) on_writable(*it->second);
        else on_readable(*it->second);
        settle(id);
      }
    }
    take_completions();
    if (Clock::now() >= next_scan) {
      check_deadlines();
      handler_.tick();
      next_scan = Clock::now() + scan_interval;
      if (released_since_trim_ >= trim_after_body_bytes && body_bytes_in_flight_.load() == 0) {
        malloc_trim(0);
        released_since_trim_ = 0;
      }
    }
  }
  listen_fd_ = -1;
}

void ConnectionFront::accept_all() {
  for (;;) {
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) {
      if (errno == EINTR) continue;
      return;  // EAGAIN, or out of descriptors (retried on the next event)
    }
    const int yes = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
    auto owned = std::make_unique<Connection>(config_.framing);
    Connection& c = *owned;
    c.id = next_id_++;
    c.fd = fd;
    c.since = Clock::now();
    peer_of(fd, c.remote_ip, c.remote_port);
    connections_[c.id] = std::move(owned);
    ++connection_count_;
    epoll_event e{};
    e.events = EPOLLIN | EPOLLONESHOT;
    e.data.u64 = c.id;
    epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, fd, &e);
    // Over the limit: answered at once (a refused connection lingers only
    // briefly, and past twice the limit it is simply closed).
    if (connections_.size() > config_.max_connections) {
      if (connections_.size() > 2 * config_.max_connections) {
        close_connection(c);
        continue;
      }
      refuse(c, {front_error(503, "overloaded", "Too many connections",
                             "the server holds its limit of " + std::to_string(config_.max_connections) +
                                 " connections; retry shortly"),
                 1, nullptr});
      settle(c.id);
    }
  }
}

// Every descriptor is registered one-shot: epoll reports it once, then not
// again (not even a hang-up) until it is armed anew. So a connection a worker
// holds gets no event, and each pass of the loop over a connection ends by
// arming it for what its phase waits for.
void ConnectionFront::settle(uint64_t id) {
  const auto it = connections_.find(id);
  if (it == connections_.end()) return;  // closed
  Connection& c = *it->second;
  if (c.phase == Connection::Phase::busy) return;
  epoll_event e{};
  e.events = (c.phase == Connection::Phase::writing ? EPOLLOUT : EPOLLIN) | EPOLLONESHOT;
  e.data.u64 = c.id;
  epoll_ctl(epoll_fd_, EPOLL_CTL_MOD, c.fd, &e);
}

void ConnectionFront::on_readable(Connection& c) {
  char buffer[read_chunk_bytes];
  const ssize_t n = ::recv(c.fd, buffer, sizeof buffer, 0);
  if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
    close_connection(c);  // the client went away (or finished reading a refusal)
    return;
  }
  if (n < 0) return;
  if (c.phase == Connection::Phase::draining) {
    c.drained += static_cast<size_t>(n);
    // A client may still send a whole refused body before it reads the answer.
    if (c.drained > config_.framing.max_body_bytes + config_.framing.max_head_bytes) close_connection(c);
    return;
  }
  if (c.phase == Connection::Phase::idle) {
    c.phase = Connection::Phase::head;
    c.since = Clock::now();
  }
  c.in.append(buffer, static_cast<size_t>(n));
  advance(c);
}

void ConnectionFront::advance(Connection& c) {
  using Phase = Connection::Phase;
  const auto over_budget = [&] {
    return Refusal{front_error(503, "overloaded", "Too many request bodies in flight",
                               "the server holds its limit of " + std::to_string(config_.max_body_bytes_in_flight) +
                                   " bytes of request bodies; retry shortly"),
                   1, &c.request.head()};
  };
  for (;;) {
    if (c.phase == Phase::idle && !c.in.empty()) {
      c.phase = Phase::head;
      c.since = Clock::now();
    }
    FramingError error;
    const RequestAssembler::Step step = c.request.step(c.in, error);
    switch (step) {
      case RequestAssembler::Step::need_more:
        // A chunked body is admitted as it grows.
        if (c.phase == Phase::body && c.request.body_bytes() > c.reserved) {
          const size_t grown = c.request.body_bytes() - c.reserved;
          if (!reserve_body_bytes(grown)) return refuse(c, over_budget());
          c.reserved += grown;
        }
        return;
      case RequestAssembler::Step::refused:
        return refuse(c, {error, 0, c.request.reading_body() ? &c.request.head() : nullptr});
      case RequestAssembler::Step::head_ready: {
        const RequestHead& head = c.request.head();
        const size_t declared = head.content_length.value_or(0);
        if (declared > 0 && !reserve_body_bytes(declared)) return refuse(c, over_budget());
        c.reserved = declared;
        c.phase = Phase::body;
        c.since = Clock::now();
        if (head.expect_continue && (declared > 0 || head.chunked) && c.in.empty()) {
          static constexpr std::string_view go_on = "HTTP/1.1 100 Continue\r\n\r\n";
          [[maybe_unused]] const ssize_t sent = ::send(c.fd, go_on.data(), go_on.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
        }
        continue;
      }
      case RequestAssembler::Step::request_ready: {
        if (c.request.body_bytes() > c.reserved) {
          const size_t grown = c.request.body_bytes() - c.reserved;
          if (!reserve_body_bytes(grown)) return refuse(c, over_budget());
          c.reserved += grown;
        }
        FramedRequest request = c.request.take();
        request.remote_ip = c.remote_ip;
        request.remote_port = c.remote_port;
        return dispatch(c, std::move(request));
      }
    }
  }
}

void ConnectionFront::dispatch(Connection& c, FramedRequest request) {
  ++c.requests;
  request.last = c.requests >= config_.keep_alive_max_requests || stopping_;
  if (handler_.answer_inline(request.head)) {
    std::string out;
    bool keep = false;
    try {
      keep = handler_.handle(request, out);
    } catch (...) {
      out.clear();
    }
    release_body_bytes(c.reserved);
    c.reserved = 0;
    if (out.empty()) {
      close_connection(c);
      return;
    }
    c.out = std::move(out);
    c.out_sent = 0;
    c.close_after_write = !keep || request.last;
    c.linger = false;
    flush(c);
    return;
  }
  if (dispatched_.load() >= config_.max_in_flight) {
    refuse(c, {front_error(503, "overloaded", "Too many requests in flight",
                           "the server is at its limit of " + std::to_string(config_.max_in_flight) +
                               " requests in flight; retry shortly"),
               1, &request.head});
    return;
  }
  c.phase = Connection::Phase::busy;  // disarmed since its event: no event until it is settled
  ++dispatched_;
  const size_t lane = handler_.grid(request.head) ? 1 : 0;
  {
    std::lock_guard lock(jobs_mutex_);
    jobs_[lane].push_back({&c, std::move(request), c.reserved});
  }
  jobs_ready_[lane].notify_one();
}

void ConnectionFront::worker_loop(size_t lane) {
  std::deque<Job>& jobs = jobs_[lane];
  for (;;) {
    Job job;
    {
      std::unique_lock lock(jobs_mutex_);
      jobs_ready_[lane].wait(lock, [&] { return workers_stop_ || !jobs.empty(); });
      if (jobs.empty()) return;
      job = std::move(jobs.front());
      jobs.pop_front();
    }
    Connection& c = *job.connection;
    std::string out;
    bool keep = false;
    try {
      keep = handler_.handle(job.request, out);
    } catch (...) {
      out.clear();  // the handler guards itself; a failure here only loses this connection
    }
    // The worker owns the connection until it hands it back: it writes what
    // the socket takes now, and the front writes the rest.
    const bool last = job.request.last;
    job.request = FramedRequest{};  // the request's memory goes before the answer is written
    c.out = std::move(out);
    c.out_sent = 0;
    c.close_after_write = !keep || last || c.out.empty();
    if (!c.out.empty() && !send_some(c.fd, c.out, c.out_sent)) c.close_after_write = true, c.out_sent = c.out.size();
    {
      std::lock_guard lock(done_mutex_);
      done_.push_back(&c);
    }
    // The loop takes completions at every pass: wake it only if it sleeps.
    if (loop_waiting_.exchange(false)) {
      const uint64_t one = 1;
      [[maybe_unused]] const ssize_t n = ::write(wake_fd_, &one, sizeof one);
    }
  }
}

void ConnectionFront::take_completions() {
  std::vector<Connection*> done;
  {
    std::lock_guard lock(done_mutex_);
    done.swap(done_);
  }
  for (Connection* c : done) {
    --dispatched_;
    release_body_bytes(c->reserved);
    c->reserved = 0;
    c->linger = false;
    if (stopping_) c->close_after_write = true;
    if (c->out_sent < c->out.size()) {
      c->phase = Connection::Phase::writing;
      c->deadline = Clock::now() + config_.write_timeout +
                    std::chrono::seconds((c->out.size() - c->out_sent) / std::max<size_t>(1, config_.min_body_bytes_per_s));
    } else {
      finish_output(*c);
    }
    settle(c->id);
  }
}

void ConnectionFront::refuse(Connection& c, const Refusal& refusal) {
  release_body_bytes(c.reserved);
  c.reserved = 0;
  std::string out;
  try {
    out = handler_.refusal(refusal);
  } catch (...) {
  }
  c.out = std::move(out);
  c.out_sent = 0;
  c.in.clear();
  c.close_after_write = true;
  c.linger = true;
  flush(c);
}

void ConnectionFront::flush(Connection& c) {
  if (!send_some(c.fd, c.out, c.out_sent)) {
    close_connection(c);
    return;
  }
  if (c.out_sent < c.out.size()) {
    if (c.phase != Connection::Phase::writing) {
      c.phase = Connection::Phase::writing;
      c.deadline = Clock::now() + config_.write_timeout +
                   std::chrono::seconds(c.out.size() / std::max<size_t>(1, config_.min_body_bytes_per_s));
    }
    return;
  }
  finish_output(c);
}

void ConnectionFront::on_writable(Connection& c) { flush(c); }

void ConnectionFront::finish_output(Connection& c) {
  c.out.clear();
  c.out.shrink_to_fit();
  c.out_sent = 0;
  if (c.close_after_write) {
    // Half-close, then read and discard what the client still sends until it
    // closes: closing with unread data would reset the connection and the
    // client could lose the answer (a lingering close, as nginx does).
    ::shutdown(c.fd, SHUT_WR);
    c.phase = Connection::Phase::draining;
    c.deadline = Clock::now() + linger_time;
    c.in.clear();
    return;
  }
  c.phase = Connection::Phase::idle;
  c.since = Clock::now();
  if (!c.in.empty()) advance(c);  // a pipelined request already here
}

void ConnectionFront::close_connection(Connection& c) {
  release_body_bytes(c.reserved);
  c.reserved = 0;
  epoll_ctl(epoll_fd_, EPOLL_CTL_DEL, c.fd, nullptr);
  ::close(c.fd);
  --connection_count_;
  connections_.erase(c.id);  // destroys c
}

void ConnectionFront::check_deadlines() {
  using Phase = Connection::Phase;
  const auto now = Clock::now();
  std::vector<Connection*> expired_idle, expired_request, expired_io;
  for (auto& [id, owned] : connections_) {
    Connection& c = *owned;
    switch (c.phase) {
      case Phase::idle:
        if (now - c.since > config_.keep_alive_timeout || stopping_) expired_idle.push_back(&c);
        break;
      case Phase::head:
        if (now - c.since > config_.header_timeout) expired_request.push_back(&c);
        break;
      case Phase::body: {
        const double late_s = std::chrono::duration<double>(now - c.since - config_.body_grace).count();
        if (late_s > 0 &&
            static_cast<double>(c.request.body_bytes_received()) < late_s * static_cast<double>(config_.min_body_bytes_per_s))
          expired_request.push_back(&c);
        break;
      }
      case Phase::writing:
      case Phase::draining:
        if (now > c.deadline) expired_io.push_back(&c);
        break;
      case Phase::busy:
        break;
    }
  }
  for (Connection* c : expired_idle) close_connection(*c);
  for (Connection* c : expired_io) close_connection(*c);
  for (Connection* c : expired_request) {
    const uint64_t id = c->id;
    const bool in_head = c->phase == Phase::head;
    refuse(*c, {front_error(408, "request-timeout", "The request took too long to arrive",
                            in_head ? "the request line and headers did not arrive within " +
                                          std::to_string(config_.header_timeout.count()) + " ms"
                                    : "the body arrived slower than " + std::to_string(config_.min_body_bytes_per_s) +
                                          " bytes per second"),
                0, in_head ? nullptr : &c->request.head()});
    settle(id);
  }
}

bool ConnectionFront::reserve_body_bytes(size_t bytes) {
  size_t held = body_bytes_in_flight_.load();
  do {
    if (held + bytes > config_.max_body_bytes_in_flight && held > 0) return false;
  } while (!body_bytes_in_flight_.compare_exchange_weak(held, held + bytes));
  return true;
}

void ConnectionFront::release_body_bytes(size_t bytes) {
  body_bytes_in_flight_ -= bytes;
  released_since_trim_ += bytes;
}

}  // namespace milstol::server
