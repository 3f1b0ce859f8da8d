// `fandeck run` as a child process for tests: started headless (SDL's
// offscreen driver), ready when it says READY=1 on a notify socket the test
// owns, asked through its control socket. Every wait is on an event; the
// guard only ends a wait that a hung daemon would make endless.
#pragma once

#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace fandeck::test {



using nlohmann::json;

// The longest any one wait may take before the test gives up: a guard
// against a hung daemon, never what the test waits for.
inline constexpr int guard_ms = 30000;

inline int connect_to(const std::string& path) {
  int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::snprintf(a.sun_path, sizeof a.sun_path, "%s", path.c_str());
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  timeval tv{guard_ms / 1000, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  return fd;
}

// One line from `fd`, without its newline ("" if the peer hung up first).
inline std::string read_line(int fd) {
  std::string reply;
  char c;
  while (::read(fd, &c, 1) == 1 && c != '\n') reply += c;
  return reply;
}

// One command, one reply line ("" if the daemon dropped us).
inline std::string ask(const std::string& path, const std::string& line) {
  int fd = connect_to(path);
  if (fd < 0) return "no connection";
  std::string out = line + "\n";
  (void)::write(fd, out.data(), out.size());
  std::string reply = read_line(fd);
  ::close(fd);
  return reply;
}

// Whether the peer has hung up on `fd` (without waiting).
inline bool hung_up(int fd) {
  char c;
  const ssize_t n = ::recv(fd, &c, 1, MSG_DONTWAIT | MSG_PEEK);
  return n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK);
}

// Plays systemd's side of sd_notify: the daemon says READY=1 once its
// first frame is up, RELOADING=1 / READY=1 around a reload, STOPPING=1.
struct NotifySocket {
  std::string path;
  int fd = -1;
  explicit NotifySocket(std::string p) : path(std::move(p)) {
    fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::snprintf(a.sun_path, sizeof a.sun_path, "%s", path.c_str());
    ::unlink(path.c_str());
    REQUIRE(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
  }
  ~NotifySocket() {
    ::close(fd);
    ::unlink(path.c_str());
  }
  // Reads datagrams until one holds `what`; false if none does before the guard.
  bool wait_for(const std::string& what) {
    for (;;) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, guard_ms) != 1) return false;
      char buf[512];
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n > 0 && std::string(buf, static_cast<std::size_t>(n)).find(what) != std::string::npos) return true;
    }
  }
};

struct Daemon {
  pid_t pid = -1;
  std::string sock, log, config;
  std::unique_ptr<NotifySocket> notify;
  bool ready = false;
  // `args`: more of `fandeck run`'s options (--touch-recording FILE ...).
  explicit Daemon(const std::string& tag, const std::string& extra_config = "", const std::vector<std::string>& args = {}) {
    const std::string base = "/tmp/fandeck-run-" + tag + "-" + std::to_string(::getpid());
    sock = base + ".sock";
    log = base + ".log";
    config = base + ".toml";
    notify = std::make_unique<NotifySocket>(base + ".notify");
    std::ofstream(config) << "[display]\nwidth = 640\nheight = 400\nfullscreen = false\n" << extra_config;
    pid = fork();
    if (pid == 0) {
      setenv("SDL_VIDEODRIVER", "offscreen", 1);
      setenv("NOTIFY_SOCKET", notify->path.c_str(), 1);
      freopen(log.c_str(), "w", stderr);
      std::vector<std::string> words{"fandeck", "run", "--window", "--config", config, "--control", sock};
      words.insert(words.end(), args.begin(), args.end());
      std::vector<char*> argv;
      for (std::string& w : words) argv.push_back(w.data());
      argv.push_back(nullptr);
      execv(FANDECK_BIN, argv.data());
      _exit(127);
    }
    ready = notify->wait_for("READY=1");  // the socket is bound before the first frame
  }
  std::string log_text() const {
    std::ifstream in(log);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // The fan's state, asked for until `holds` is true of it; false if it
  // never is within `asks` answers (each answer is one turn of the loop).
  // The whole `state` answer, asked for until `holds` is true of it.
  template <typename Pred>
  bool wait_reply(Pred holds, int asks = 20000) {
    for (int i = 0; i < asks; ++i) {
      const json reply = json::parse(ask(sock, "state"), nullptr, false);
      if (reply.is_object() && reply.value("ok", false) && holds(reply)) return true;
    }
    return false;
  }
  template <typename Pred>
  bool wait_state(Pred holds, int asks = 20000) {
    for (int i = 0; i < asks; ++i) {
      const json reply = json::parse(ask(sock, "state"), nullptr, false);
      if (reply.is_object() && reply.value("ok", false) && holds(reply["state"]["fan"])) return true;
    }
    return false;
  }
  ~Daemon() {
    if (pid > 0) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
    std::remove(log.c_str());
    std::remove(config.c_str());
  }
};

inline bool all_attached(const json& blades) {
  for (const json& b : blades) {
    if (!b.value("attached", true)) return false;
    if (b.contains("children") && !all_attached(b["children"])) return false;
  }
  return true;
}


// Open descriptors of process `pid`.
// The process's open sockets (its listeners and connections) only.
inline int socket_count(pid_t pid) {
  int n = 0;
  std::error_code ec;
  for (auto& e : std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/fd")) {
    const std::string target = std::filesystem::read_symlink(e.path(), ec).string();
    n += target.rfind("socket:", 0) == 0;
  }
  return n;
}

}  // namespace fandeck::test
