#include "daemon/run_sources.h"

#include <filesystem>
#include <ostream>

#include "daemon/evdev_source.h"
#include "daemon/libinput_seat.h"
#include "daemon/metrics.h"
#include "daemon/run_schedule.h"
#include "daemon/run_tables.h"

namespace fandeck {

namespace {

constexpr std::int64_t retry_device_us = 1'000'000;

}  // namespace

std::unique_ptr<TouchSource> open_touch(const TouchSettings& t, std::ostream& log) {
  try {
    if (t.backend == TouchBackend::libevdev) {
      if (t.device.empty() || !std::filesystem::exists(t.device)) return nullptr;
      return std::make_unique<EvdevSource>(t.device);
    }
    return std::make_unique<LibinputSource>(t.seat);
  } catch (const std::exception& e) {
    log << "fandeck: touch input: " << e.what() << '\n';
    return nullptr;
  }
}

Sources::Sources(const TouchSettings& settings, std::ostream& log) : settings_(settings), log_(log) {
  touch_ = open_touch(settings_, log_);
}

Sources::~Sources() = default;

void Sources::retry(std::int64_t now) {
  if (touch_ && touch_->connected()) return;
  if (now < next_retry_us_) return;
  // libinput's seat stays open and reports hot-plugged devices itself; a
  // device node is opened again.
  if (!touch_ || settings_.backend == TouchBackend::libevdev) {
    touch_ = open_touch(settings_, log_);
    // libinput queues the devices it found at start without making its fd
    // readable: the first read must not wait for a wake-up.
    unread_ = touch_ != nullptr;
  }
  const bool connected = touch_ && touch_->connected();
  if (!connected && !said_waiting_ && !unread_) {
    log_ << "fandeck: no touchscreen yet; waiting for one to be plugged in\n";
    said_waiting_ = true;
  }
  next_retry_us_ = now + retry_device_us;
}

void Sources::watch(Schedule& schedule) {
  retry(schedule.now());
  const bool connected = touch_ && touch_->connected();
  if (metrics_ && connected != was_connected_) connected ? metrics_->touchscreen_added() : metrics_->touchscreen_removed();
  if (connected && !was_connected_) {  // tests wait for this line before they touch
    log_ << "fandeck: touchscreen " << touch_->describe() << '\n';
    said_waiting_ = false;
  }
  was_connected_ = connected;
  // A seat's descriptor also reports hot-plug; an unplugged node's only errors.
  const bool listening = touch_ && (touch_->connected() || settings_.backend == TouchBackend::libinput);
  slot_ = listening ? schedule.watch(touch_->fd()) : -1;
  if (!touch_ || !touch_->connected()) schedule.wake_by(unread_ ? schedule.now() : next_retry_us_);
}

std::int64_t Sources::dispatch(const Schedule& schedule, Tables& tables) {
  if (!touch_ || (!schedule.ready(slot_) && !unread_)) return -1;
  unread_ = false;
  frames_.clear();
  touch_->read(frames_);
  for (const TouchFrame& f : frames_) tables.feed(f);
  return frames_.empty() ? -1 : frames_.front().t_us;  // the oldest: latency counts from it
}

}  // namespace fandeck
