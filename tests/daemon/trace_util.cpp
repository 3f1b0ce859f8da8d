#include "trace_util.h"

#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace fandeck::test {

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

Run run(const std::string& command) {
  char out_tmpl[] = "/tmp/fandeck-test-out-XXXXXX";
  char err_tmpl[] = "/tmp/fandeck-test-err-XXXXXX";
  int o = mkstemp(out_tmpl), e = mkstemp(err_tmpl);
  close(o);
  close(e);
  std::string full = "(" + command + ") >" + out_tmpl + " 2>" + err_tmpl;
  int st = std::system(full.c_str());
  Run r;
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = slurp(out_tmpl);
  r.err = slurp(err_tmpl);
  unlink(out_tmpl);
  unlink(err_tmpl);
  return r;
}

std::vector<std::pair<std::int64_t, std::vector<bool>>> slot_states(const std::vector<TouchFrame>& frames,
                                                                     int slots) {
  std::vector<std::pair<std::int64_t, std::vector<bool>>> out;
  for (const TouchFrame& f : frames) {
    std::vector<bool> down(static_cast<std::size_t>(slots), false);
    for (const Contact& c : f.contacts)
      if (c.state != ContactState::up && c.slot < slots) down[static_cast<std::size_t>(c.slot)] = true;
    if (out.empty() || out.back().second != down) out.emplace_back(f.t_us, down);
  }
  return out;
}

}  // namespace fandeck::test
