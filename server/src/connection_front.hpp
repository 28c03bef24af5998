#pragma once
// The connection front: one epoll thread accepts every connection and reads
// each request whole (head and body) before a worker sees it, with deadlines
// on the head, a minimum body rate and an idle keep-alive timeout, so a slow
// or idle client costs a little memory and never a worker. Complete requests
// go to one of two fixed pools of workers, one for quick requests and one
// for grids (many runs each), so that quick requests never queue behind
// grids; responses are written back without blocking a worker on a slow
// reader. What is over a limit (connections, requests in
// flight, body bytes in flight) is answered at once with a 503 instead of
// waiting; framing the server refuses is answered with a 4xx/5xx problem.
#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "request_framing.hpp"

namespace milstol::server {

struct FrontConfig {
  FramingLimits framing;
  unsigned workers = 4;       // for quick requests
  unsigned grid_workers = 2;  // for grids
  size_t max_connections = 4096;         // beyond it a new connection gets 503 and is closed
  size_t max_in_flight = 512;            // requests queued or being handled; beyond it: 503
  size_t max_body_bytes_in_flight = 16u << 20;  // bodies held at once; beyond it: 503
  size_t keep_alive_max_requests = 10000;
  std::chrono::milliseconds keep_alive_timeout{5000};  // idle between requests
  std::chrono::milliseconds header_timeout{10000};     // from a request's first byte to its blank line
  std::chrono::milliseconds body_grace{5000};          // then the body must average min_body_bytes_per_s
  size_t min_body_bytes_per_s = 16384;
  std::chrono::milliseconds write_timeout{10000};  // plus the response's size at min_body_bytes_per_s
};

// A request refused before routing: the front answers it and closes.
struct Refusal {
  FramingError error;
  int retry_after_s = 0;          // > 0: a Retry-After header
  const RequestHead* head = nullptr;  // when the head was read
};

class RequestHandler {
 public:
  virtual ~RequestHandler() = default;
  // Handles one request, appending the whole response to `out`; false when
  // the connection must close after it.
  virtual bool handle(const FramedRequest& request, std::string& out) = 0;
  // The whole response to a refusal (the front closes the connection after).
  virtual std::string refusal(const Refusal& refusal) = 0;
  // True for requests cheap enough to answer on the front's own thread,
  // never queued behind work (the health probes).
  virtual bool answer_inline(const RequestHead& head) const = 0;
  // True for requests that go to the grid workers.
  virtual bool grid(const RequestHead&) const { return false; }
  // Called on the front's thread about every 0.1 s.
  virtual void tick() {}
};

struct FrontStats {
  size_t connections = 0, dispatched = 0, body_bytes_in_flight = 0;
};

class ConnectionFront {
 public:
  ConnectionFront(const FrontConfig& config, RequestHandler& handler);
  ~ConnectionFront();

  // Serves connections accepted on `listen_fd` (bound and listening) until
  // stop(): then stops accepting, lets the requests in progress finish and
  // their answers go out, and returns.
  void run(int listen_fd);
  // Safe from any thread, and from a signal-waiting thread.
  void stop();
  FrontStats stats() const;

 private:
  struct Connection;
  struct Job {
    Connection* connection;
    FramedRequest request;
    size_t reserved_body_bytes;
  };

  void accept_all();
  void on_readable(Connection& c);
  void on_writable(Connection& c);
  void advance(Connection& c);  // parse what has arrived; dispatch or refuse
  void dispatch(Connection& c, FramedRequest request);
  void refuse(Connection& c, const Refusal& refusal);
  void flush(Connection& c);
  void finish_output(Connection& c);
  void close_connection(Connection& c);
  void settle(uint64_t id);
  void check_deadlines();
  void take_completions();
  void worker_loop(size_t lane);
  bool reserve_body_bytes(size_t bytes);
  void release_body_bytes(size_t bytes);

  const FrontConfig config_;
  RequestHandler& handler_;
  int epoll_fd_ = -1;
  int wake_fd_ = -1;  // eventfd: completions and stop
  int listen_fd_ = -1;
  std::unordered_map<uint64_t, std::unique_ptr<Connection>> connections_;  // by id; the loop thread's
  uint64_t next_id_ = 16;
  size_t released_since_trim_ = 0;  // body bytes that came and went since memory was last trimmed
  std::atomic<bool> stopping_{false};
  std::atomic<size_t> connection_count_{0}, dispatched_{0}, body_bytes_in_flight_{0};

  std::mutex jobs_mutex_;
  std::condition_variable jobs_ready_[2];  // by lane: quick, grid
  std::deque<Job> jobs_[2];
  bool workers_stop_ = false;
  std::vector<std::thread> workers_;

  std::atomic<bool> loop_waiting_{false};  // in epoll_wait: a completion must wake it
  std::mutex done_mutex_;
  std::vector<Connection*> done_;  // handed back by the workers
};

}  // namespace milstol::server
