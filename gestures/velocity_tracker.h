// Least-squares velocity of one contact, in mm/s and normalised units/s.
//
// Like Android's LSQ2 and Flutter's VelocityTracker: fit a polynomial to
// the recent positions against the events' own timestamps and take its
// slope at the newest sample. Unlike them, the horizon and the "finger
// stopped" gaps scale with the measured report interval, so a 38 Hz IR frame
// gets as many samples as a 250 Hz PCAP panel, and a delayed release still
// reads the motion before it.
#pragma once

#include <array>
#include <cstdint>

#include "gestures/recognizer_config.h"

namespace fandeck {

struct Velocity {
  double x_mm_s = 0, y_mm_s = 0;
  double nx_s = 0, ny_s = 0;
  int samples = 0;  // samples the fit used; 0 when the result is "at rest"
};

class VelocityTracker {
 public:
  explicit VelocityTracker(const VelocityConfig& config = {}) : config_(config) {}

  // A sample from a frame. A timestamp equal to the newest replaces it (two
  // frames in one instant); an older one is ignored; a position identical
  // to the newest is no sample at all: the decoder lists every contact in
  // every frame, but the device did not report this one moving (it rests,
  // or its release is being delayed), like evdev sending no event.
  void add(std::int64_t t_us, double x_mm, double y_mm, double nx, double ny);
  void clear() { count_ = 0; }

  // The velocity while the contact is down, at t_us: zero once no motion
  // has been reported for the stop gap.
  Velocity current(std::int64_t t_us) const;
  // The velocity at a release at t_up_us: zero when the last sample is
  // older than the (longer) release gap.
  Velocity at_release(std::int64_t t_up_us) const;

  // Median of the recent sample intervals, microseconds (0 if unknown),
  // at most VelocityConfig::max_interval_ms.
  double interval_us() const;

 private:
  struct Sample {
    std::int64_t t_us;
    double x, y, nx, ny;
  };
  static constexpr int capacity = 64;

  const Sample& newest(int back) const {
    return ring_[static_cast<std::size_t>((head_ + capacity - 1 - back) % capacity)];
  }
  double gap_us(double ms, double frames) const;
  Velocity fit(double max_gap_us) const;
  // The fit's pieces: how many newest samples it uses, whether the newest
  // of them rest in place, and the per-series slopes (x, y, nx, ny).
  int fit_window(double max_gap_us, double interval) const;
  bool resting(int n, double interval) const;
  std::array<double, 4> slopes(int n) const;

  VelocityConfig config_;
  std::array<Sample, capacity> ring_{};
  int head_ = 0;   // next write position
  int count_ = 0;
};

}  // namespace fandeck
