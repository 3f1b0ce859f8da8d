// SignalPipe: turns SIGHUP (reload), SIGTERM and SIGINT (stop) into a file
// descriptor the main loop polls, so a signal never runs daemon code inside a
// handler. The handler only sets a flag and writes one byte (the self-pipe
// trick); take() reads and clears the flags on the loop's own time.
//
// Unlike signalfd this needs no signal mask in every thread (SDL starts
// threads of its own). Create it before SDL_Init(): SDL installs its own
// SIGINT/SIGTERM handlers only where the handler is still SIG_DFL. (Keep
// SDL's other handlers: on KMSDRM they restore the console keyboard.)
#pragma once

#include <signal.h>

#include <initializer_list>
#include <vector>

namespace fandeck {

class SignalPipe {
 public:
  // Installs handlers for `signals`. Only one SignalPipe may exist at a time.
  // Throws std::system_error if the pipe or a handler cannot be set up.
  explicit SignalPipe(std::initializer_list<int> signals);
  ~SignalPipe();  // restores the previous handlers
  SignalPipe(const SignalPipe&) = delete;
  SignalPipe& operator=(const SignalPipe&) = delete;

  int fd() const { return read_fd_; }  // poll for POLLIN

  // Whether `signal` arrived since the last take(signal); clears it.
  // Drains the pipe, so call it for every signal of interest once fd() is readable.
  bool take(int signal);

 private:
  void release();
  int read_fd_ = -1;
  int write_fd_ = -1;
  std::vector<int> signals_;
  std::vector<struct sigaction> saved_;
};

}  // namespace fandeck
