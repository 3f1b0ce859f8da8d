// bench-read: the recording readers on generated worst cases near the
// 64 MiB cap, each read in a child process so its peak memory is its own:
//   {"<case>": {"file_mb":..., "read_s":..., "peak_rss_mb":..., "rss_per_file_byte":...,
//               "events":..., "damaged":...}, ...}
// Cases: a legal libinput record, the same with a quote left open near the
// end, a legal evemu file, and evemu of P: lines. Usage: bench-read [MiB]
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "daemon/recording.h"

using namespace fandeck;

namespace {

void write_yaml(const std::string& path, std::size_t bytes, bool open_quote) {
  std::ofstream out(path, std::ios::binary);
  out << "version: 1\ndevices:\n- evdev:\n    codes: {0: [0], 3: [47, 53, 54, 57]}\n"
         "    absinfo: {47: [0, 9, 0, 0, 0], 53: [0, 1000, 0, 0, 10], 54: [0, 1000, 0, 0, 10], 57: [0, 65535, 0, 0, 0]}\n"
         "  events:\n";
  std::size_t n = 0;
  for (long i = 0; static_cast<std::size_t>(out.tellp()) < bytes; ++i) {
    if (open_quote && static_cast<std::size_t>(out.tellp()) > bytes - 4096 && n++ == 0) out << "  - evdev:\n    - [\"1, 0, 0, 0, 0]\n";
    out << "  - evdev:\n    - [" << i / 1000 << ", " << (i % 1000) * 1000 << ", 3, 53, " << i % 1000 << "]\n"
        << "    - [" << i / 1000 << ", " << (i % 1000) * 1000 << ", 0, 0, 0]\n";
  }
}

void write_evemu(const std::string& path, std::size_t bytes, bool props) {
  std::ofstream out(path, std::ios::binary);
  out << "N: generated\nA: 35 0 1000 0 0\nA: 36 0 1000 0 0\n";
  for (long i = 0; static_cast<std::size_t>(out.tellp()) < bytes; ++i) {
    if (props) out << "P: ff ff ff ff ff ff ff ff\n";
    else out << "E: " << i / 1000 << "." << (100000 + i % 1000) << " 3 35 " << i % 1000 << "\nE: " << i / 1000 << "." << (100000 + i % 1000) << " 0 0 0\n";
  }
}

// Reads `path` in a child; prints one JSON member.
void measure(const char* name, const std::string& path, bool first) {
  const double mb = static_cast<double>(std::ifstream(path, std::ios::ate | std::ios::binary).tellg()) / (1 << 20);
  int pipefd[2];
  if (pipe(pipefd) != 0) return;
  const pid_t pid = fork();
  if (pid == 0) {
    close(pipefd[0]);
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t events = 0;
    int damaged = 0;
    try {
      Recording r = read_recording(path);
      events = r.events.size();
      damaged = r.damage ? 1 : 0;
    } catch (const InputError&) {
      damaged = 2;  // refused
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    dprintf(pipefd[1], "%.3f %zu %d", s, events, damaged);
    _exit(0);
  }
  close(pipefd[1]);
  char buf[128] = {};
  ssize_t got = read(pipefd[0], buf, sizeof buf - 1);
  close(pipefd[0]);
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  double s = 0;
  std::size_t events = 0;
  int damaged = 0;
  if (got > 0) std::sscanf(buf, "%lf %zu %d", &s, &events, &damaged);
  const double rss_mb = ru.ru_maxrss / 1024.0;
  std::printf("%s\"%s\":{\"file_mb\":%.1f,\"read_s\":%.3f,\"peak_rss_mb\":%.1f,\"rss_per_file_byte\":%.2f,"
              "\"events\":%zu,\"result\":\"%s\"}",
              first ? "" : ",", name, mb, s, rss_mb, rss_mb / mb, events,
              damaged == 0 ? "ok" : damaged == 1 ? "damaged" : "refused");
  std::remove(path.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t mib = argc > 1 ? std::stoul(argv[1]) : 60;
  const std::string base = "/tmp/bench-read-" + std::to_string(getpid());
  std::printf("{");
  write_yaml(base + ".yaml", mib << 20, false);
  measure("libinput_record", base + ".yaml", true);
  write_yaml(base + ".yaml", mib << 20, true);
  measure("libinput_record_open_quote", base + ".yaml", false);
  write_evemu(base + ".evemu", mib << 20, false);
  measure("evemu", base + ".evemu", false);
  write_evemu(base + ".evemu", mib << 20, true);
  measure("evemu_props", base + ".evemu", false);
  std::printf("}\n");
}
