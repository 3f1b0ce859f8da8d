// bench-replay: the whole pipeline on the bundled tour recording.
//   realtime_x_headless     simulated seconds per wall second, no drawing
//                           (the fastest of five; _first: the first of them)
//   realtime_x_render_1080p the same, drawing every 1/60 s frame at 1920x1080
//   frame_us_p50 / p99      from a frame's arrival to its picture being ready
//                           (recognise, bind, step, draw), per input frame
//   present_latency_ms_p50 / p99  the GPU path, headless (offscreen driver),
//                           vsync off: from an input frame's arrival to its
//                           frame presented and finished on the GPU
//   present_renderer        the path that measured it ("cpu" if no GL context)
//   peak_rss_kb             of this process after the replays
//   idle_cpu_percent        `fandeck run` under SDL's offscreen driver, at
//                           rest for 10 s, from /proc/PID/stat
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "daemon/config.h"
#include "daemon/mt_decoder.h"
#include "daemon/present_latency.h"
#include "daemon/recording.h"
#include "daemon/settings.h"
#include "daemon/table.h"
#include "renderer/renderer.h"

using namespace fandeck;
using wall = std::chrono::steady_clock;

namespace {

double seconds_since(wall::time_point t0) { return std::chrono::duration<double>(wall::now() - t0).count(); }

// One replay; returns the wall time. Frame times go to `frame_us` if given.
double replay(const Recording& rec, const std::vector<TouchFrame>& frames, Renderer* r,
              std::vector<double>* frame_us) {
  Table table(table_options(default_config(), 1920, 1080));
  const std::int64_t t0 = rec.events.front().t_us, t_end = rec.events.back().t_us;
  auto start = wall::now();
  std::size_t next = 0;
  table.advance_to(t0);
  for (std::int64_t t = t0; t <= t_end + 16'666; t += 16'666) {
    while (next < frames.size() && frames[next].t_us <= t) {
      auto f0 = wall::now();
      table.feed(frames[next++]);
      table.advance_to(frames[next - 1].t_us);
      if (r) r->draw(table.snapshot());
      if (frame_us) frame_us->push_back(seconds_since(f0) * 1e6);
    }
    table.advance_to(t);
    if (r) r->draw(table.snapshot());
  }
  return seconds_since(start);
}

// As `fandeck run` presents: each input frame fed, the fan stepped to it,
// drawn, presented, and the GPU waited for.
void present_replay(const std::vector<TouchFrame>& frames, Renderer& r, PresentLatency& latency) {
  Table table(table_options(default_config(), 1920, 1080));
  table.advance_to(frames.front().t_us);
  for (const TouchFrame& f : frames) {
    const auto arrived = wall::now();
    table.feed(f);
    table.advance_to(f.t_us);
    r.draw(table.snapshot());
    r.present();
    r.finish();
    latency.record(seconds_since(arrived) * 1e3);
  }
}

long cpu_ticks(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string s((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  auto close = s.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream in(s.substr(close + 2));
  std::string field;
  long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && in >> field; ++i) {
    if (i == 14) utime = std::stol(field);
    if (i == 15) stime = std::stol(field);
  }
  return utime + stime;
}

double idle_cpu_percent(double seconds) {
  std::string sock = "/tmp/fandeck-bench-" + std::to_string(getpid());
  pid_t pid = fork();
  if (pid == 0) {
    setenv("SDL_VIDEODRIVER", "offscreen", 1);
    freopen("/dev/null", "w", stderr);
    execl(FANDECK_BIN, "fandeck", "run", "--window", "--control", sock.c_str(), nullptr);
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::seconds(2));  // start-up and the first frames
  long a = cpu_ticks(pid);
  auto t0 = wall::now();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  long b = cpu_ticks(pid);
  double wall_s = seconds_since(t0);
  kill(pid, SIGTERM);
  int st = 0;
  waitpid(pid, &st, 0);
  if (a < 0 || b < 0) return -1;
  return 100.0 * static_cast<double>(b - a) / static_cast<double>(sysconf(_SC_CLK_TCK)) / wall_s;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : FANDECK_TOUR;
  const Recording rec = read_recording(path);
  const std::vector<TouchFrame> frames = decode_all(rec.device, rec.events);
  const double span_s = static_cast<double>(rec.events.back().t_us - rec.events.front().t_us) / 1e6;

  // Headless: the fastest of five replays, as bench-physics keeps the fastest
  // run (the first also pays for cold caches and the allocator's first pages).
  const double first_s = replay(rec, frames, nullptr, nullptr);
  double headless_s = first_s;
  for (int k = 1; k < 5; ++k) headless_s = std::min(headless_s, replay(rec, frames, nullptr, nullptr));
  RendererOptions ro;
  ro.width = 1920;
  ro.height = 1080;
  auto renderer = Renderer::create(ro);
  std::vector<double> frame_us;
  const double render_s = replay(rec, frames, renderer.get(), &frame_us);

  setenv("SDL_VIDEODRIVER", "offscreen", 0);
  RendererOptions go = ro;
  go.backend = Backend::automatic;
  go.vsync = false;
  auto gpu = Renderer::create(go);
  PresentLatency latency;
  if (gpu && !frames.empty()) present_replay(frames, *gpu, latency);

  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double idle = idle_cpu_percent(10);
  std::printf(
      "{\"recording\":\"%s\",\"span_s\":%.2f,\"input_frames\":%zu,\"realtime_x_headless\":%.1f,"
      "\"realtime_x_headless_first\":%.1f,"
      "\"realtime_x_render_1080p\":%.2f,\"frame_us_p50\":%.0f,\"frame_us_p99\":%.0f,\"peak_rss_kb\":%ld,"
      "\"idle_cpu_percent\":%.2f,\"present_latency_ms_p50\":%.2f,\"present_latency_ms_p99\":%.2f,"
      "\"present_renderer\":\"%s\"}\n",
      path.substr(path.rfind('/') + 1).c_str(), span_s, frames.size(), span_s / headless_s, span_s / first_s,
      span_s / render_s,
      percentile(frame_us, 0.5), percentile(frame_us, 0.99), ru.ru_maxrss, idle, latency.p50(), latency.p99(),
      gpu ? backend_name(gpu->backend()) : "none");
}
