#include "tests/umock/live_frames.h"

#include <linux/input.h>
#include <poll.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "trace_util.h"

namespace fandeck::umock {

namespace {
const char* state_name(ContactState s) {
  return s == ContactState::down ? "down" : s == ContactState::up ? "up" : "move";
}
std::string say(const Touch& t) {
  std::ostringstream o;
  o << "contact " << std::get<0>(t) << " slot " << std::get<1>(t) << ' ' << state_name(std::get<2>(t))
    << (std::get<3>(t) ? " cancelled" : "") << (std::get<4>(t) ? " palm" : "") << " at " << std::get<5>(t) << ','
    << std::get<6>(t);
  return o.str();
}
}  // namespace

std::vector<Trace> traces() {
  std::vector<Trace> out;
  const std::string dir = FANDECK_TRACES;
  for (auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string p = e.path().string();
    if (e.path().extension() == ".evemu") out.push_back({p, {}});
    if (e.path().extension() == ".events") out.push_back({p, dir + "/evemu-devices_ntrig-multitouch.desc"});
  }
  // Synthetic traces a device can send as they are; not the SYN_DROPPED ones
  // (a live drop resyncs, see the drop test), not two devices in one file.
  // Nor those libevdev rewrites, as it would a kernel's: a slot index past
  // the last slot, a tracking id changed without a -1 between
  // (slot-overflow, tracking-reuse, clock-step-back, ends-inside-frame).
  for (const char* name : {"palm.evemu", "palm-reused-slot.evemu", "protocol-a.evemu", "protocol-a-20-contacts.evemu",
                           "single-touch.evemu", "extreme-axes.evemu"})
    if (std::filesystem::exists(dir + "/synthetic/" + name)) out.push_back({dir + "/synthetic/" + name, {}});
  std::sort(out.begin(), out.end(), [](const Trace& a, const Trace& b) { return a.path < b.path; });
  return out;
}

Recording read(const Trace& t) { return read_recording(t.path, t.desc); }

std::string test_file_frames(const Trace& t) {
  std::string cmd = std::string(FANDECK_BIN) + " frames '" + t.path + "'" + (t.desc.empty() ? "" : " --desc '" + t.desc + "'");
  return test::run(cmd).out;
}

void pump(TouchSource& src, std::vector<TouchFrame>& out, int ms) {
  pollfd p{src.fd(), POLLIN, 0};
  ::poll(&p, 1, ms);
  src.read(out);
}

std::vector<Touch> touches(const std::vector<TouchFrame>& frames) {
  std::map<int, int> order;
  std::map<int, std::pair<int, int>> last;
  std::vector<Touch> out;
  int next = 0;
  for (const TouchFrame& f : frames)
    for (const Contact& c : f.contacts) {
      auto [it, fresh] = order.try_emplace(c.id, next);
      if (fresh) ++next;
      const int n = it->second;
      if (c.state == ContactState::move && !fresh && last[n] == std::pair{c.x, c.y}) continue;
      last[n] = {c.x, c.y};
      if (c.state == ContactState::up) order.erase(c.id);  // an id may come back as a new contact
      out.emplace_back(n, c.slot, c.state, c.cancelled, c.palm, c.x, c.y);
    }
  return out;
}

std::vector<Touch> as_libinput_sees(const std::vector<Touch>& file) {
  std::map<int, bool> gone;  // by contact: landed as a palm, or cancelled as one
  std::vector<Touch> out;
  for (Touch t : file) {
    const int n = std::get<0>(t);
    if (std::get<2>(t) == ContactState::down) gone[n] = std::get<4>(t);
    if (gone[n]) continue;
    if (std::get<4>(t)) {  // became a palm: libinput's TOUCH_CANCEL, at the last position
      gone[n] = true;
      for (auto it = out.rbegin(); it != out.rend(); ++it)
        if (std::get<0>(*it) == n) {
          out.emplace_back(n, std::get<1>(t), ContactState::up, true, false, std::get<5>(*it), std::get<6>(*it));
          break;
        }
      continue;
    }
    out.push_back(t);
  }
  return out;
}

std::vector<Touch> landings_and_lifts(const std::vector<Touch>& touches) {
  std::vector<Touch> out;
  for (const Touch& t : touches)
    if (std::get<2>(t) != ContactState::move) out.push_back(t);
  return out;
}

std::string differ(const std::vector<Touch>& a, const std::vector<Touch>& b, int tolerance) {
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    const bool same = std::get<0>(a[i]) == std::get<0>(b[i]) && std::get<1>(a[i]) == std::get<1>(b[i]) &&
                      std::get<2>(a[i]) == std::get<2>(b[i]) && std::get<3>(a[i]) == std::get<3>(b[i]) &&
                      std::get<4>(a[i]) == std::get<4>(b[i]) &&
                      std::abs(std::get<5>(a[i]) - std::get<5>(b[i])) <= tolerance &&
                      std::abs(std::get<6>(a[i]) - std::get<6>(b[i])) <= tolerance;
    if (!same) return "touch " + std::to_string(i) + ": " + say(a[i]) + " against " + say(b[i]);
  }
  if (a.size() != b.size())
    return std::to_string(a.size()) + " touches against " + std::to_string(b.size()) + (a.size() > b.size() ? ", first extra: " + say(a[b.size()]) : ", first missing: " + say(b[a.size()]));
  return {};
}

}  // namespace fandeck::umock
