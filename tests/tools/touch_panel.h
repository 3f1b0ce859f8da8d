// A virtual protocol-B touchscreen that turns finger positions into the
// kernel's event stream (slots, tracking ids, only changed values, BTN_TOUCH,
// SYN_REPORT), for writing synthetic recordings with exact ground truth.
#pragma once

#include <linux/input.h>

#include <map>
#include <vector>

#include <glm/vec2.hpp>

#include "daemon/recording.h"

namespace fandeck::test {

class TouchPanel {
 public:
  // A width x height panel whose units are screen pixels, `res` units per mm.
  TouchPanel(int width, int height, int res, int slots = 10) : slots_(slots) {
    rec_.device.name = "fandeck virtual tour panel";
    rec_.device.bustype = BUS_VIRTUAL;
    rec_.device.properties = {INPUT_PROP_DIRECT};
    rec_.device.codes[EV_SYN] = {SYN_REPORT, SYN_MT_REPORT, SYN_DROPPED};
    rec_.device.codes[EV_KEY] = {BTN_TOUCH};
    rec_.device.codes[EV_MSC] = {MSC_TIMESTAMP};
    auto axis = [&](int code, int max, int r) {
      rec_.device.abs[code] = AbsAxis{0, 0, max, 0, 0, r};
      rec_.device.codes[EV_ABS].insert(code);
    };
    axis(ABS_X, width - 1, res);
    axis(ABS_Y, height - 1, res);
    axis(ABS_MT_SLOT, slots - 1, 0);
    axis(ABS_MT_POSITION_X, width - 1, res);
    axis(ABS_MT_POSITION_Y, height - 1, res);
    axis(ABS_MT_TRACKING_ID, 65535, 0);
    rec_.format = RecordingFormat::libinput_record;
  }

  // One frame at t_us: `fingers` maps a finger (tracking id) to where it is;
  // fingers missing from the map lift. Returns false if nothing changed.
  bool frame(std::int64_t t_us, const std::map<int, glm::vec2>& fingers) {
    std::vector<RawEvent> ev;
    auto put = [&](int type, int code, int value) {
      ev.push_back({t_us, static_cast<std::uint16_t>(type), static_cast<std::uint16_t>(code), value});
    };
    auto select = [&](int slot) {
      if (slot != current_) put(EV_ABS, ABS_MT_SLOT, slot);
      current_ = slot;
    };
    const bool was_touching = !down_.empty();
    for (auto it = down_.begin(); it != down_.end();) {
      if (fingers.count(it->first)) { ++it; continue; }
      select(it->second.slot);
      put(EV_ABS, ABS_MT_TRACKING_ID, -1);
      free_.push_back(it->second.slot);
      it = down_.erase(it);
    }
    for (auto& [id, p] : fingers) {
      const int x = static_cast<int>(p.x + 0.5f), y = static_cast<int>(p.y + 0.5f);
      auto it = down_.find(id);
      if (it == down_.end()) {
        int slot = next_slot();
        if (slot < 0) continue;  // more fingers than slots: the panel drops it
        select(slot);
        put(EV_ABS, ABS_MT_TRACKING_ID, id);
        put(EV_ABS, ABS_MT_POSITION_X, x);
        put(EV_ABS, ABS_MT_POSITION_Y, y);
        down_[id] = {slot, x, y};
        continue;
      }
      if (it->second.x != x || it->second.y != y) select(it->second.slot);
      if (it->second.x != x) put(EV_ABS, ABS_MT_POSITION_X, x);
      if (it->second.y != y) put(EV_ABS, ABS_MT_POSITION_Y, y);
      it->second.x = x;
      it->second.y = y;
    }
    if (was_touching != !down_.empty()) put(EV_KEY, BTN_TOUCH, down_.empty() ? 0 : 1);
    if (ev.empty()) return false;
    put(EV_SYN, SYN_REPORT, 0);
    rec_.events.insert(rec_.events.end(), ev.begin(), ev.end());
    return true;
  }

  // A frame without touch data: extends the recording to t_us.
  void idle_until(std::int64_t t_us) {
    rec_.events.push_back({t_us, EV_MSC, MSC_TIMESTAMP, static_cast<std::int32_t>(t_us & 0x7fffffff)});
    rec_.events.push_back({t_us, EV_SYN, SYN_REPORT, 0});
  }

  Recording& recording() { return rec_; }

 private:
  struct Down {
    int slot, x, y;
  };
  int next_slot() {
    if (!free_.empty()) {
      int s = free_.front();
      free_.erase(free_.begin());
      return s;
    }
    return used_ < slots_ ? used_++ : -1;
  }
  Recording rec_;
  std::map<int, Down> down_;
  std::vector<int> free_;
  int used_ = 0, slots_ = 10, current_ = 0;
};

}  // namespace fandeck::test
