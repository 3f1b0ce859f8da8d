// Sources: the run loop's part that owns the touchscreens. Each touch
// source is bound to one table: with one table it reads every touchscreen
// (today's kiosk); with several ([[table]] touchscreen), one libinput
// source per table reads only the touchscreens its table names, or one
// libevdev node per table, so a touch on one panel never reaches another
// table's fan. A touchscreen no table names is ignored, with a log line.
// Missing sources are retried once a second (hot-plug).
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "daemon/config.h"
#include "daemon/touch_source.h"
#include "daemon/touchscreen_route.h"

namespace fandeck {

class Metrics;
class Schedule;
class Tables;

// The configured touch source, or nullptr (logged) when it cannot be opened.
std::unique_ptr<TouchSource> open_touch(const TouchSettings& settings, std::ostream& log);

class Sources {
 public:
  // The touchscreens of `config`'s tables; or, when `recordings` are given,
  // those recordings instead, each played as a touchscreen named as its
  // device into the table that name maps to, all at once on the first
  // round from then on (the table's own clock runs ahead of the wall: a
  // test's run gives the state a replay does).
  Sources(const Config& config, const std::vector<std::string>& recordings, std::ostream& log);
  ~Sources();
  Sources(const Sources&) = delete;
  Sources& operator=(const Sources&) = delete;

  // Opens a missing source when its retry is due; watches the open ones.
  void watch(Schedule& schedule);
  // Reads whatever is ready and feeds it to the tables. Returns, per
  // table, its oldest frame's time (the kernel's stamp, CLOCK_MONOTONIC),
  // or -1 for none.
  std::vector<std::int64_t> dispatch(const Schedule& schedule, Tables& tables);
  // Touchscreens appearing and going away counted into `metrics`.
  void report_to(Metrics& metrics) { metrics_ = &metrics; }

 private:
  struct Feed {  // one touch source, bound to one table
    std::size_t table = 0;
    TouchSettings settings;  // libevdev: the table's node in `device`
    bool filtered = false;   // libinput: only the table's touchscreens
    std::unique_ptr<TouchSource> touch;
    std::int64_t next_retry_us = 0;
    bool said_waiting = false, was_connected = false;
    bool unread = false;  // opened and not read yet
    int slot = -1;
  };
  struct Played {  // a recording as a touchscreen
    std::size_t table = 0;
    std::vector<TouchFrame> frames;
  };
  void add_feeds(const Config& config);
  void add_recording(const std::string& path);
  std::unique_ptr<TouchSource> open(Feed& feed);
  std::string table_prefix(const Feed& feed) const;
  bool accepts(std::size_t table, const TouchscreenId& id);
  void retry(Feed& feed, std::int64_t now_us);
  void play(std::int64_t now_us, Tables& tables, std::vector<std::int64_t>& oldest);

  std::ostream& log_;
  TouchscreenRoute route_;
  std::vector<Feed> feeds_;
  std::vector<Played> played_;
  std::set<std::string> said_ignored_;  // nodes logged as matching no table
  std::vector<TouchFrame> frames_;
  Metrics* metrics_ = nullptr;
};

}  // namespace fandeck
