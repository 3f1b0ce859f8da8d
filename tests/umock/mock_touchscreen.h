// A touchscreen made of a umockdev testbed: any recording's device
// description becomes a sysfs node with the udev properties of a
// touchscreen (ID_INPUT=1, ID_INPUT_TOUCHSCREEN=1), a /dev/input/eventN
// node backed by a PTY, and evdev ioctl answers from the live state
// (EvdevState). Its events are written into the PTY, stamped on
// CLOCK_MONOTONIC, one SYN_REPORT frame per write.
//
// Needs the process to run under libumockdev-preload (tests/umock/main.cpp
// re-executes itself so). umockdev 0.17.16 limits this works around:
// - libudev 252 calls a device initialised only when /run/udev/data/cMAJ:MIN
//   exists, and umockdev does not redirect /run: main.cpp gives the process
//   a private /run (needs root) and plug() writes that file there. Without
//   it, a device is only seen when added after the reader started (hotplug
//   through the monitor skips the check).
// - libinput checks the node's fstat() device number against udev's, and
//   fstat is not redirected: the mocked device gets the PTY's number.
// - libinput drains a device when it opens it: write only once it has.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "daemon/input_device.h"
#include "tests/umock/evdev_state.h"

namespace fandeck::umock {

// Why mocked devices cannot run in this process; empty when they can.
std::string unavailable();
// Why a device present before its reader started is not seen (no private
// /run for libudev's database); empty when it is.
std::string no_udev_database();

class MockTouchscreen {
 public:
  // Describes /dev/input/event<number>; plug() makes it appear.
  MockTouchscreen(const DeviceInfo& device, int number);
  ~MockTouchscreen();
  MockTouchscreen(const MockTouchscreen&) = delete;
  MockTouchscreen& operator=(const MockTouchscreen&) = delete;

  void plug();    // sysfs, udev properties, node, ioctls; an "add" uevent
  void unplug();  // a "remove" uevent; the node goes, its readers hang up
  bool plugged() const { return master_ >= 0; }
  const std::string& node() const { return node_; }
  // Event times are the recording's plus this: CLOCK_MONOTONIC at the first
  // write after plug() less the first event's time.
  std::int64_t base_us() const { return base_us_; }
  // Stamps the events `us` ahead of the clock (before the first write): a
  // reader slower than the recording still has each frame before its
  // stamp comes round, as when a real panel's frames are read on time.
  // And never hands a frame over later than that: a kernel stamps a frame
  // as it hands it over, so a reader's clock can never have passed the
  // stamp of a frame it has not read. A writer that fell behind (this
  // process starved under load) moves that frame and the rest of the
  // recording later, to half a second ahead; delivered() says where.
  void lead(std::int64_t us) { lead_us_ = us; }
  // The events as written since plug(), their times on the recording's
  // clock (stamp - base_us()): the recording a reader saw.
  const std::vector<RawEvent>& delivered() const { return delivered_; }
  EvdevState& state() { return *state_; }

  // Called while waiting for a reader: read the source under test (in this
  // process), or nothing when the reader is another process.
  using Pump = std::function<void()>;
  // Writes the events, a SYN_REPORT frame at a time, each once a reader has
  // taken the one before. False if no reader took them (10 s without progress).
  bool play(const std::vector<RawEvent>& events, const Pump& pump = {});
  // The kernel's buffer overflow: `lost` change the device's state but are
  // never read; the reader gets SYN_DROPPED instead.
  bool drop(const std::vector<RawEvent>& lost, const Pump& pump = {});
  // Waits until a reader has taken everything written (pumping meanwhile).
  bool wait_taken(const Pump& pump = {});

  // For umockdev's worker thread.
  void taken(long bytes);

 private:
  bool write_frame(const std::vector<RawEvent>& frame, const Pump& pump);

  std::string node_, parent_syspath_, syspath_, udev_db_;
  int number_ = 0;
  std::unique_ptr<EvdevState> state_;
  std::int64_t base_us_ = 0;   // the first frame's: recording time -> stamp
  std::int64_t shift_us_ = 0;  // how much later a writer that fell behind stamps the rest
  std::int64_t lead_us_ = 0;
  std::vector<RawEvent> delivered_;
  int master_ = -1, slave_ = -1;
  void* handler_ = nullptr;  // UMockdevIoctlBase*
  std::mutex mutex_;
  std::condition_variable cv_;
  long written_ = 0, taken_ = 0;
};

}  // namespace fandeck::umock
