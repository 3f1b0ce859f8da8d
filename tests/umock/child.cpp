#include "tests/umock/child.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <sstream>

namespace fandeck::umock {

Child::Child(const std::vector<std::string>& args) {
  int out[2], err[2];
  if (pipe2(out, O_CLOEXEC) != 0 || pipe2(err, O_CLOEXEC) != 0) return;
  std::vector<std::string> all{FANDECK_BIN};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_ = fork();
  if (pid_ == 0) {
    dup2(out[1], 1);
    dup2(err[1], 2);
    execv(argv[0], argv.data());
    _exit(127);
  }
  ::close(out[1]);
  ::close(err[1]);
  out_fd_ = out[0];
  err_fd_ = err[0];
}

Child::~Child() {
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    finish();
  }
}

void Child::drain(int ms) {
  pollfd p[2] = {{out_fd_, POLLIN, 0}, {err_fd_, POLLIN, 0}};
  if (::poll(p, 2, ms) <= 0) return;
  char buf[4096];
  for (int i = 0; i < 2; ++i) {
    if (!(p[i].revents & (POLLIN | POLLHUP))) continue;
    const ssize_t n = ::read(p[i].fd, buf, sizeof buf);
    if (n > 0) (i ? err_ : out_).append(buf, static_cast<std::size_t>(n));
    if (n == 0) {
      ::close(p[i].fd);
      (i ? err_fd_ : out_fd_) = -1;
    }
  }
}

bool Child::wait_for(const std::string& text) {
  for (int i = 0; i < 200; ++i) {  // 20 s: a bound on failure
    if (err_.find(text) != std::string::npos) return true;
    if (out_fd_ < 0 && err_fd_ < 0) return false;
    drain(100);
  }
  return err_.find(text) != std::string::npos;
}

void Child::signal(int sig) {
  if (pid_ > 0) kill(pid_, sig);
}

int Child::finish() {
  while (out_fd_ >= 0 || err_fd_ >= 0) drain(1000);
  int status = 0;
  if (pid_ > 0) waitpid(pid_, &status, 0);
  pid_ = -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

std::vector<TouchFrame> parse_frames(const std::string& json_lines) {
  std::vector<TouchFrame> out;
  std::istringstream in(json_lines);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const auto j = nlohmann::json::parse(line);
    TouchFrame f;
    f.t_us = j["t_us"];
    for (const auto& o : j["contacts"]) {
      Contact c;
      c.id = o["id"];
      c.slot = o["slot"];
      const std::string s = o["state"];
      c.state = s == "down" ? ContactState::down : s == "up" ? ContactState::up : ContactState::move;
      c.palm = o["palm"];
      c.cancelled = o.value("cancelled", false);
      c.x = o["x"];
      c.y = o["y"];
      c.x_mm = o["x_mm"];
      c.y_mm = o["y_mm"];
      c.nx = o["nx"];
      c.ny = o["ny"];
      f.contacts.push_back(c);
    }
    out.push_back(f);
  }
  return out;
}

}  // namespace fandeck::umock
