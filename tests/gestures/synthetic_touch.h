// Synthetic TouchFrame streams with exact ground truth, for the gesture
// tests and benches: fingers follow known paths in millimetres, a simulated
// panel samples them at a chosen report rate (regular or jittered), adds
// position noise, and may delay each release.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "gestures/touch_frame.h"

namespace fandeck::synthetic {

// A 55" 16:9 table, the size the defaults are tuned for.
inline constexpr SurfaceSize table{1218.0, 685.0};
inline constexpr std::int32_t device_max = 32767;

inline Contact contact(std::int32_t id, ContactState state, double x_mm, double y_mm,
                       SurfaceSize size = table) {
  Contact c;
  c.id = id;
  c.slot = id % 16;
  c.state = state;
  c.x_mm = x_mm;
  c.y_mm = y_mm;
  c.nx = x_mm / size.width_mm;
  c.ny = y_mm / size.height_mm;
  c.x = static_cast<std::int32_t>(std::lround(c.nx * device_max));
  c.y = static_cast<std::int32_t>(std::lround(c.ny * device_max));
  return c;
}

inline Contact down(std::int32_t id, double x, double y) { return contact(id, ContactState::down, x, y); }
inline Contact move(std::int32_t id, double x, double y) { return contact(id, ContactState::move, x, y); }
inline Contact up(std::int32_t id, double x, double y) { return contact(id, ContactState::up, x, y); }

inline TouchFrame frame_ms(double t_ms, std::vector<Contact> contacts) {
  return {static_cast<std::int64_t>(std::llround(t_ms * 1000.0)), std::move(contacts)};
}

struct Point {
  double x = 0, y = 0;
};

struct Finger {
  std::int32_t id = 1;
  double t_down_ms = 0, t_lift_ms = 100;  // physical contact
  double release_delay_ms = 0;            // the panel reports the lift this late
  std::function<Point(double t_s)> path;  // mm, t_s = seconds since t_down
  bool palm = false;
  bool cancelled = false;  // the up is reported as a cancel
};

struct Panel {
  double rate_hz = 100;
  double jitter = 0;     // each interval is period * (1 + jitter * U(-1, 1))
  double noise_mm = 0;   // Gaussian sigma per axis
  std::uint32_t seed = 1;
  SurfaceSize size = table;
};

// Samples the fingers at the panel's report times from the first landing
// to the last reported release. Every contact down is listed in every
// frame; during a delayed release its last reported position repeats.
inline std::vector<TouchFrame> render(const std::vector<Finger>& fingers, const Panel& panel) {
  std::vector<TouchFrame> frames;
  if (fingers.empty()) return frames;
  std::mt19937 rng(panel.seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, panel.noise_mm > 0 ? panel.noise_mm : 1.0);
  double t0 = fingers[0].t_down_ms, t_end = 0;
  for (const Finger& f : fingers) {
    t0 = std::min(t0, f.t_down_ms);
    t_end = std::max(t_end, f.t_lift_ms + f.release_delay_ms);
  }
  const double period = 1000.0 / panel.rate_hz;
  std::vector<int> phase(fingers.size(), 0);  // 0 not yet down, 1 down, 2 gone
  std::vector<Point> last(fingers.size());
  for (double t = t0;; t += period * (1.0 + panel.jitter * uniform(rng))) {
    TouchFrame frame;
    frame.t_us = static_cast<std::int64_t>(std::llround(t * 1000.0));
    for (std::size_t i = 0; i < fingers.size(); ++i) {
      const Finger& f = fingers[i];
      if (phase[i] == 2 || t < f.t_down_ms) continue;
      ContactState state = phase[i] == 0 ? ContactState::down : ContactState::move;
      Point p = last[i];
      if (t >= f.t_lift_ms + f.release_delay_ms && phase[i] == 1) {
        state = ContactState::up;
      } else if (t < f.t_lift_ms) {
        p = f.path((t - f.t_down_ms) / 1000.0);
        if (panel.noise_mm > 0) {
          p.x += noise(rng);
          p.y += noise(rng);
        }
        last[i] = p;
      } else if (phase[i] == 0) {
        continue;  // lifted before the panel ever saw it
      }
      Contact c = contact(f.id, state, p.x, p.y, panel.size);
      c.palm = f.palm;
      c.cancelled = state == ContactState::up && f.cancelled;
      frame.contacts.push_back(c);
      phase[i] = state == ContactState::up ? 2 : 1;
    }
    if (!frame.contacts.empty()) frames.push_back(std::move(frame));
    if (t > t_end) break;
  }
  return frames;
}

// Paths.
inline std::function<Point(double)> still(Point p) {
  return [p](double) { return p; };
}
// Lands at p, eases from rest to velocity v (mm/s) over ramp_s, then keeps it:
// the velocity at any time after the ramp is exactly v.
inline std::function<Point(double)> flick(Point p, Point v, double ramp_s = 0.08) {
  return [=](double t) {
    const double s = t < ramp_s ? t * t / (2 * ramp_s) : t - ramp_s / 2;  // integral of min(t/ramp, 1)
    return Point{p.x + v.x * s, p.y + v.y * s};
  };
}
// Moves at constant velocity v for move_s, then rests where it got to.
inline std::function<Point(double)> move_then_rest(Point p, Point v, double move_s) {
  return [=](double t) {
    const double s = std::min(t, move_s);
    return Point{p.x + v.x * s, p.y + v.y * s};
  };
}

}  // namespace fandeck::synthetic
