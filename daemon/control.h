// ControlServer: the daemon's Unix stream socket (/run/fandeck/control).
// One command per line in, one line of JSON out; `subscribe` turns the
// connection into a stream of gesture JSON lines (publish()).
//
// It never blocks the main loop: every socket is non-blocking, a client
// gets a bounded outbound buffer, and clients that stall (send nothing, send
// an endless line, or stop reading) are dropped. The caller owns the clock:
// every call takes `now_ms` from a monotonic clock, so timeouts follow the
// loop's time and tests need no sleeps.
//
// In the main loop:
//   std::vector<pollfd> fds = control.poll_fds();   // + the loop's own fds
//   const int t = control.next_timeout_ms(now);      // -1: no client timeout pending
//   poll(fds.data(), fds.size(), t < 0 ? loop_ms : std::min(loop_ms, t));
//   control.handle_ready(fds, now_ms(), handler);    // skips fds it does not own
//   for (each gesture) control.publish(gesture_json_line, now_ms());
#pragma once

#include <poll.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "daemon/control_command.h"

namespace fandeck {

// Implemented by the daemon. The reply is an object; the server adds
// "ok": true unless the handler set "ok" itself (set "ok": false and "error"
// to refuse). A handler that throws gets {"ok":false,"error":<what()>}.
class ControlHandler {
 public:
  virtual ~ControlHandler() = default;
  virtual nlohmann::json handle(const ControlCommand& command) = 0;
};

struct ControlLimits {
  std::size_t max_line = 4096;          // bytes per command, newline excluded
  std::size_t max_outbound = 256 * 1024;  // unsent reply/stream bytes per client
  std::size_t max_clients = 32;         // further connections are refused
  std::int64_t idle_ms = 10000;         // no complete command for this long: drop
                                        // (subscribers are exempt: they only read)
  std::int64_t write_stall_ms = 5000;   // output pending, none accepted this long: drop
};

class ControlServer {
 public:
  // Binds `path` (replacing a stale socket, refusing a live one or a
  // non-socket file), mode 0660, group `fandeck` when that group exists.
  // Throws std::runtime_error with a `path: reason` message on failure.
  ControlServer(std::string path, ControlLimits limits = {});
  ~ControlServer();  // closes every client and unlinks the socket
  ControlServer(const ControlServer&) = delete;
  ControlServer& operator=(const ControlServer&) = delete;

  // The descriptors to poll, with the events each wants. Append them to the
  // main loop's poll set and hand the whole result back to handle_ready().
  std::vector<pollfd> poll_fds() const;
  // Accepts, reads, dispatches to `handler`, writes and drops as the
  // revents say; also applies the timeouts. Entries for other fds are ignored.
  void handle_ready(const std::vector<pollfd>& fds, std::int64_t now_ms, ControlHandler& handler);
  // poll() on the server's own descriptors, then handle_ready(). For tests and
  // simple loops. Returns poll()'s result.
  int poll_once(int timeout_ms, std::int64_t now_ms, ControlHandler& handler);

  // Drops clients past their timeouts. handle_ready() calls it; call it
  // yourself when poll() timed out.
  void expire(std::int64_t now_ms);
  // Milliseconds until the next timeout can fire (a poll timeout), -1 if none.
  int next_timeout_ms(std::int64_t now_ms) const;

  // Sends one JSON line (without its newline) to every subscriber.
  void publish(std::string_view json_line, std::int64_t now_ms);

  const std::string& path() const { return path_; }
  std::size_t client_count() const { return clients_.size(); }
  std::size_t subscriber_count() const;

 private:
  struct Client;
  void accept_clients(std::int64_t now_ms);
  void read_from(Client& c, std::int64_t now_ms, ControlHandler& handler);
  void queue(Client& c, std::string_view line, std::int64_t now_ms);
  void flush(Client& c, std::int64_t now_ms);
  void reap();

  std::string path_;
  ControlLimits limits_;
  int listen_fd_ = -1;
  std::vector<std::unique_ptr<Client>> clients_;
};

// `fandeck ctl [--control PATH] CMD...`: sends the words as one command and
// prints the reply line to `out`; after `subscribe`, prints streamed lines
// until the daemon closes the connection. Returns 0 if the reply has
// "ok": true, 1 if not, 2 if the daemon could not be reached or timed out.
int ctl_command(const std::string& socket_path, const std::vector<std::string>& words,
                std::ostream& out, std::ostream& err, int timeout_ms = 5000);

}  // namespace fandeck
