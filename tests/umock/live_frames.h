// What the mocked-device tests share: the traces, driving a source in this
// process while a mock plays, and frames reduced to what two sources must
// agree on.
#pragma once

#include <string>
#include <tuple>
#include <vector>

#include "daemon/recording.h"
#include "daemon/touch_source.h"
#include "tests/umock/mock_touchscreen.h"

namespace fandeck::umock {

struct Trace {
  std::string path, desc;  // desc: the .desc of a split evemu recording
};
// Every real trace in tests/traces/, and the synthetic ones whose frames a
// live device can give unchanged (no SYN_DROPPED in the stream, one device).
std::vector<Trace> traces();
Recording read(const Trace& t);
// `fandeck frames` on the trace's file: its JSON lines.
std::string test_file_frames(const Trace& t);

// Reads `src` for up to `ms` ms, appending frames (one poll + read).
void pump(TouchSource& src, std::vector<TouchFrame>& out, int ms = 100);
// Reads until `done` holds (or 10 s pass: a bound on failure).
template <class Done>
bool pump_until(TouchSource& src, std::vector<TouchFrame>& out, Done done);

// A contact event two sources must agree on: the order a contact first
// appeared in, its slot, state, cancelled, palm, and position in device
// units. Moves that repeat a contact's last position are left out: libinput
// sends no motion where nothing moved.
using Touch = std::tuple<int, int, ContactState, bool, bool, int, int>;
std::vector<Touch> touches(const std::vector<TouchFrame>& frames);
// The file's touches as libinput reports them: a contact that lands as a
// palm is never seen, one that becomes a palm is cancelled there.
std::vector<Touch> as_libinput_sees(const std::vector<Touch>& file);
// Only landings and lifts: for protocol A, where libinput's mtdev, set up
// from the fd, filters jitter below its default fuzz (range / 250) and the
// decoder's hand-fed mtdev does not.
std::vector<Touch> landings_and_lifts(const std::vector<Touch>& touches);
// Empty when `a` and `b` agree within `tolerance` device units; else the
// first difference, said.
std::string differ(const std::vector<Touch>& a, const std::vector<Touch>& b, int tolerance);

template <class Done>
bool pump_until(TouchSource& src, std::vector<TouchFrame>& out, Done done) {
  for (int i = 0; i < 100 && !done(); ++i) pump(src, out);
  return done();
}

}  // namespace fandeck::umock
