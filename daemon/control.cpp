#include "daemon/control.h"

#include <fcntl.h>
#include <grp.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ostream>
#include <stdexcept>

namespace fandeck {
namespace {

using json = nlohmann::json;

std::string dump_line(const json& j) {
  // Replace, never throw: labels and paths may hold invalid UTF-8.
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string error_line(std::string_view reason) {
  return dump_line(json{{"ok", false}, {"error", reason}});
}

// Best effort and never blocking: a last word to a client being dropped.
void send_last_word(int fd, std::string_view reason) {
  const std::string line = error_line(reason) + "\n";
  [[maybe_unused]] ssize_t n = send(fd, line.data(), line.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
}

bool make_address(const std::string& path, sockaddr_un& addr) {
  std::memset(&addr, 0, sizeof addr);
  addr.sun_family = AF_UNIX;
  if (path.empty() || path.size() >= sizeof addr.sun_path) return false;
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  return true;
}

[[noreturn]] void fail(const std::string& path, const std::string& what, int err) {
  throw std::runtime_error(path + ": " + what + (err ? std::string(": ") + std::strerror(err) : ""));
}

}  // namespace

struct ControlServer::Client {
  int fd = -1;
  std::string in;                  // bytes of an unfinished command
  std::string out;                 // bytes not yet accepted by the socket
  std::int64_t last_command_ms = 0;  // connect or last complete command
  std::int64_t last_progress_ms = 0; // output last started or moved
  bool subscriber = false;
  bool closing = false;            // drop once `out` is sent
  bool dead = false;               // drop now
};

ControlServer::ControlServer(std::string path, ControlLimits limits)
    : path_(std::move(path)), limits_(limits) {
  sockaddr_un addr;
  if (!make_address(path_, addr)) fail(path_, "socket path empty or longer than 107 bytes", 0);

  struct stat st;
  if (lstat(path_.c_str(), &st) == 0) {
    if (!S_ISSOCK(st.st_mode)) fail(path_, "exists and is not a socket", 0);
    // A socket left by a crash is replaced; one with a live server is not.
    int probe = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    const bool live =
        probe >= 0 && connect(probe, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
    if (probe >= 0) close(probe);
    if (live) fail(path_, "in use by another server", 0);
    if (unlink(path_.c_str()) != 0) fail(path_, "cannot remove stale socket", errno);
  }

  listen_fd_ = socket(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) fail(path_, "socket", errno);
  auto give_up = [&](const char* what) {
    const int e = errno;
    close(listen_fd_);
    listen_fd_ = -1;
    fail(path_, what, e);
  };
  if (bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) give_up("bind");
  // Before listen(): nobody can connect while the mode is still the umask's.
  if (chmod(path_.c_str(), 0660) != 0) give_up("chmod");
  char buf[1024];
  group grp, *found = nullptr;
  if (getgrnam_r("fandeck", &grp, buf, sizeof buf, &found) == 0 && found) {
    // Fails harmlessly (EPERM) when we are not in that group; the mode still applies.
    [[maybe_unused]] int r = chown(path_.c_str(), static_cast<uid_t>(-1), found->gr_gid);
  }
  // A crowd connecting at once waits in the kernel's queue, not refused
  // there: each is accepted and answered (or told "too many clients").
  if (listen(listen_fd_, SOMAXCONN) != 0) give_up("listen");
}

ControlServer::~ControlServer() {
  for (auto& c : clients_) close(c->fd);
  if (listen_fd_ >= 0) {
    close(listen_fd_);
    unlink(path_.c_str());
  }
}

std::size_t ControlServer::subscriber_count() const {
  return static_cast<std::size_t>(std::count_if(
      clients_.begin(), clients_.end(), [](const auto& c) { return c->subscriber && !c->dead; }));
}

std::vector<pollfd> ControlServer::poll_fds() const {
  std::vector<pollfd> fds;
  fds.push_back(pollfd{listen_fd_, POLLIN, 0});
  for (const auto& c : clients_) {
    short events = 0;
    // Backpressure: a client that does not read its replies is not read either.
    if (!c->closing && c->out.size() <= limits_.max_outbound / 2) events |= POLLIN;
    if (!c->out.empty()) events |= POLLOUT;
    fds.push_back(pollfd{c->fd, events, 0});
  }
  return fds;
}

void ControlServer::accept_clients(std::int64_t now_ms) {
  // Bounded per wake-up: a connection storm must not keep the loop from drawing.
  for (int n = 0; n < 256; ++n) {
    const int fd = accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) return;  // EAGAIN, or a client that vanished before we got to it
    if (clients_.size() >= limits_.max_clients) {
      send_last_word(fd, "too many clients");
      close(fd);
      continue;
    }
    auto c = std::make_unique<Client>();
    c->fd = fd;
    c->last_command_ms = now_ms;
    c->last_progress_ms = now_ms;
    clients_.push_back(std::move(c));
  }
}

void ControlServer::queue(Client& c, std::string_view line, std::int64_t now_ms) {
  if (c.dead) return;
  if (c.out.size() + line.size() + 1 > limits_.max_outbound) {
    c.dead = true;  // a reader this far behind is not coming back
    return;
  }
  if (c.out.empty()) c.last_progress_ms = now_ms;
  c.out.append(line);
  c.out.push_back('\n');
  flush(c, now_ms);
}

void ControlServer::flush(Client& c, std::int64_t now_ms) {
  while (!c.dead && !c.out.empty()) {
    const ssize_t n = send(c.fd, c.out.data(), c.out.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      c.out.erase(0, static_cast<std::size_t>(n));
      c.last_progress_ms = now_ms;
    } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      return;
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      c.dead = true;  // EPIPE, ECONNRESET: the peer is gone
    }
  }
  if (c.out.empty() && c.closing) c.dead = true;
}

void ControlServer::read_from(Client& c, std::int64_t now_ms, ControlHandler& handler) {
  if (c.closing || c.dead) return;
  // One bounded read per wake-up keeps a flooding client from starving the frame.
  char buf[8192];
  const ssize_t n = recv(c.fd, buf, sizeof buf, MSG_DONTWAIT);
  if (n < 0) {
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) c.dead = true;
    return;
  }
  const bool eof = n == 0;
  c.in.append(buf, static_cast<std::size_t>(n));

  std::size_t start = 0;
  for (std::size_t nl; !c.closing && !c.dead && (nl = c.in.find('\n', start)) != std::string::npos;
       start = nl + 1) {
    const std::string_view line(c.in.data() + start, nl - start);
    c.last_command_ms = now_ms;
    if (line.size() > limits_.max_line) {
      queue(c, error_line("command longer than " + std::to_string(limits_.max_line) + " bytes"),
            now_ms);
      c.closing = true;
      break;
    }
    json reply;
    auto parsed = parse_control_command(line);
    if (auto* why = std::get_if<std::string>(&parsed)) {
      reply = {{"ok", false}, {"error", *why}};
    } else {
      const ControlCommand& cmd = std::get<ControlCommand>(parsed);
      if (cmd.verb == ControlCommand::Verb::subscribe) {
        c.subscriber = true;
        reply = {{"ok", true}, {"subscribed", true}};
      } else {
        try {
          reply = handler.handle(cmd);
          if (!reply.is_object()) reply = json{{"result", std::move(reply)}};
          if (!reply.contains("ok")) reply["ok"] = true;
        } catch (const std::exception& e) {
          reply = {{"ok", false}, {"error", e.what()}};
        }
      }
    }
    queue(c, dump_line(reply), now_ms);
  }
  c.in.erase(0, std::min(start, c.in.size()));
  if (c.closing) {
    c.in.clear();
  } else if (c.in.size() > limits_.max_line) {
    // No newline in sight: resynchronising is guesswork, so say why and hang up.
    queue(c, error_line("command longer than " + std::to_string(limits_.max_line) + " bytes"),
          now_ms);
    c.in.clear();
    c.closing = true;
  }
  if (eof) c.closing = true;  // replies already queued still go out
  flush(c, now_ms);
}

void ControlServer::publish(std::string_view json_line, std::int64_t now_ms) {
  for (auto& c : clients_) {
    if (c->subscriber && !c->closing) queue(*c, json_line, now_ms);
  }
  reap();
}

void ControlServer::expire(std::int64_t now_ms) {
  for (auto& c : clients_) {
    if (c->dead) continue;
    if (!c->out.empty() && now_ms - c->last_progress_ms >= limits_.write_stall_ms) {
      c->dead = true;  // not reading: its buffer is full, a last word would not fit
    } else if (!c->subscriber && !c->closing && now_ms - c->last_command_ms >= limits_.idle_ms) {
      send_last_word(c->fd, "idle timeout");
      c->dead = true;
    }
  }
}

int ControlServer::next_timeout_ms(std::int64_t now_ms) const {
  std::int64_t best = -1;
  auto consider = [&](std::int64_t due) {
    const std::int64_t left = std::max<std::int64_t>(0, due - now_ms);
    if (best < 0 || left < best) best = left;
  };
  for (const auto& c : clients_) {
    if (!c->out.empty()) consider(c->last_progress_ms + limits_.write_stall_ms);
    if (!c->subscriber && !c->closing) consider(c->last_command_ms + limits_.idle_ms);
  }
  return static_cast<int>(std::min<std::int64_t>(best, 1 << 30));
}

void ControlServer::reap() {
  for (auto& c : clients_) {
    if (c->dead) close(c->fd);
  }
  std::erase_if(clients_, [](const auto& c) { return c->dead; });
}

void ControlServer::handle_ready(const std::vector<pollfd>& fds, std::int64_t now_ms,
                                 ControlHandler& handler) {
  for (const pollfd& p : fds) {
    if (p.fd == listen_fd_ && (p.revents & POLLIN)) accept_clients(now_ms);
  }
  for (const pollfd& p : fds) {
    if (p.revents == 0 || p.fd == listen_fd_) continue;
    auto it = std::find_if(clients_.begin(), clients_.end(),
                           [&](const auto& c) { return c->fd == p.fd; });
    if (it == clients_.end()) continue;
    Client& c = **it;
    if (p.revents & (POLLERR | POLLNVAL)) {
      c.dead = true;
      continue;
    }
    if (p.revents & (POLLIN | POLLHUP)) read_from(c, now_ms, handler);
    if (p.revents & POLLOUT) flush(c, now_ms);
    if ((p.revents & POLLHUP) && !(p.revents & POLLIN)) c.dead = true;  // both directions gone
  }
  expire(now_ms);
  reap();
}

int ControlServer::poll_once(int timeout_ms, std::int64_t now_ms, ControlHandler& handler) {
  std::vector<pollfd> fds = poll_fds();
  const int n = poll(fds.data(), fds.size(), timeout_ms);
  if (n < 0) {
    for (auto& p : fds) p.revents = 0;
  }
  handle_ready(fds, now_ms, handler);
  return n;
}

// ---- client --------------------------------------------------------------

namespace {

// The words as one command line, or "" (with the reason on err) when a
// word holds a line break.
std::string command_line(const std::vector<std::string>& words, std::ostream& err) {
  std::string line;
  for (const auto& w : words) {
    if (w.find_first_of("\r\n") != std::string::npos) {
      err << "fandeck ctl: a command is one line\n";
      return {};
    }
    if (!line.empty()) line += ' ';
    line += w;
  }
  return line + '\n';
}

// A socket connected to the daemon with `line` sent, or -1 (reason on err).
int send_command(const std::string& socket_path, const std::string& line, std::ostream& err, int timeout_ms) {
  sockaddr_un addr;
  if (!make_address(socket_path, addr)) {
    err << socket_path << ": socket path empty or longer than 107 bytes\n";
    return -1;
  }
  const int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0 || connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    err << socket_path << ": cannot connect: " << std::strerror(errno) << '\n';
    if (fd >= 0) close(fd);
    return -1;
  }
  // Commands are tiny; a blocking send to a local socket cannot stall for long,
  // but bound it anyway in case the daemon is wedged.
  timeval tv{timeout_ms / 1000, (timeout_ms % 1000) * 1000};
  setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
  if (send(fd, line.data(), line.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(line.size())) {
    err << socket_path << ": send failed: " << std::strerror(errno) << '\n';
    close(fd);
    return -1;
  }
  return fd;
}

// Prints the replies on fd until the first one (or, subscribed, until the
// daemon closes); returns 0 when the first said ok, 1 when not, 2 when none
// came. Closes fd.
int print_replies(int fd, bool subscribe, const std::string& socket_path, std::ostream& out, std::ostream& err,
                  int timeout_ms) {
  int status = -1;  // from the first reply
  std::string buf;
  for (;;) {
    std::size_t nl;
    while ((nl = buf.find('\n')) != std::string::npos) {
      const std::string reply = buf.substr(0, nl);
      buf.erase(0, nl + 1);
      const json j = status < 0 ? json::parse(reply, nullptr, false) : json();
      // `metrics` replies carry a text document: print it as it is.
      if (j.is_object() && j.contains("exposition") && j["exposition"].is_string())
        out << j["exposition"].get<std::string>() << std::flush;
      else
        out << reply << '\n' << std::flush;
      if (status < 0) {
        status = (j.is_object() && j.value("ok", false) == true) ? 0 : 1;
        if (!subscribe || status != 0) {
          close(fd);
          return status;
        }
      }
    }
    pollfd p{fd, POLLIN, 0};
    const int wait = (status < 0) ? timeout_ms : -1;  // a subscription waits for ever
    const int r = poll(&p, 1, wait);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) {
      err << socket_path << ": no reply within " << timeout_ms << " ms\n";
      close(fd);
      return 2;
    }
    char chunk[4096];
    const ssize_t n = recv(fd, chunk, sizeof chunk, 0);
    if (n <= 0) {
      close(fd);
      if (status < 0) {
        err << socket_path << ": connection closed without a reply\n";
        return 2;
      }
      return status;
    }
    buf.append(chunk, static_cast<std::size_t>(n));
  }
}

}  // namespace

int ctl_command(const std::string& socket_path, const std::vector<std::string>& words,
                std::ostream& out, std::ostream& err, int timeout_ms) {
  if (words.empty()) {
    err << "usage: fandeck ctl [--control PATH] COMMAND [ARG]\n";
    return 2;
  }
  const std::string line = command_line(words, err);
  if (line.empty()) return 2;
  const int fd = send_command(socket_path, line, err, timeout_ms);
  if (fd < 0) return 2;
  return print_replies(fd, words[0] == "subscribe", socket_path, out, err, timeout_ms);
}

}  // namespace fandeck
