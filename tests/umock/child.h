// A fandeck subcommand run as a child process, in the testbed (it inherits
// LD_PRELOAD and UMOCKDEV_DIR), with its output read through pipes.
#pragma once

#include <string>
#include <vector>

#include "gestures/touch_frame.h"

namespace fandeck::umock {

class Child {
 public:
  explicit Child(const std::vector<std::string>& args);  // args after the fandeck binary
  ~Child();
  // Reads stderr until a line holding `text` (false: it ended, or 20 s passed).
  bool wait_for(const std::string& text);
  void signal(int sig);
  void drain(int ms = 10);  // reads what it printed, so its pipes never fill
  int finish();  // waits for the exit; the exit status, or -signal if killed
  const std::string& out() const { return out_; }
  const std::string& err() const { return err_; }

 private:
  int pid_ = -1, out_fd_ = -1, err_fd_ = -1;
  std::string out_, err_;
};

// `fandeck frames` JSON lines back into frames.
std::vector<TouchFrame> parse_frames(const std::string& json_lines);

}  // namespace fandeck::umock
