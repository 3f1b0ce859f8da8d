#include "gestures/velocity_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fandeck {

void VelocityTracker::add(std::int64_t t_us, double x_mm, double y_mm, double nx, double ny) {
  if (!std::isfinite(x_mm) || !std::isfinite(y_mm) || !std::isfinite(nx) || !std::isfinite(ny))
    return;
  if (count_ > 0) {
    const Sample& last = newest(0);
    if (t_us < last.t_us) return;
    if (x_mm == last.x && y_mm == last.y && nx == last.nx && ny == last.ny) return;
    if (t_us == last.t_us) {  // same instant: keep the latest position
      ring_[static_cast<std::size_t>((head_ + capacity - 1) % capacity)] = {t_us, x_mm, y_mm, nx, ny};
      return;
    }
  }
  ring_[static_cast<std::size_t>(head_)] = {t_us, x_mm, y_mm, nx, ny};
  head_ = (head_ + 1) % capacity;
  count_ = std::min(count_ + 1, capacity);
}

double VelocityTracker::interval_us() const {
  // Median of up to 9 recent intervals: robust to a dropped frame or a burst.
  std::array<double, 9> d{};
  int n = 0;
  for (int i = 0; i + 1 < count_ && n < 9; ++i)
    d[static_cast<std::size_t>(n++)] = static_cast<double>(newest(i).t_us - newest(i + 1).t_us);
  if (n == 0) return 0;
  std::nth_element(d.begin(), d.begin() + n / 2, d.begin() + n);
  return std::min(d[static_cast<std::size_t>(n / 2)], config_.max_interval_ms * 1000.0);
}

double VelocityTracker::gap_us(double ms, double frames) const {
  return std::max(ms * 1000.0, frames * interval_us());
}

Velocity VelocityTracker::current(std::int64_t t_us) const {
  if (count_ == 0) return {};
  const double stop_gap = gap_us(config_.stop_gap_ms, config_.stop_gap_frames);
  if (static_cast<double>(t_us - newest(0).t_us) > stop_gap) return {};
  return fit(stop_gap);
}

Velocity VelocityTracker::at_release(std::int64_t t_up_us) const {
  if (count_ == 0) return {};
  const double up_gap = gap_us(config_.up_gap_ms, config_.up_gap_frames);
  if (static_cast<double>(t_up_us - newest(0).t_us) > up_gap) return {};
  return fit(gap_us(config_.stop_gap_ms, config_.stop_gap_frames));
}

// The newest samples within the horizon, with no gap over max_gap_us.
int VelocityTracker::fit_window(double max_gap_us, double interval) const {
  const double horizon_us = std::min(std::max(config_.horizon_ms * 1000.0, config_.horizon_frames * interval),
                                     config_.max_horizon_ms * 1000.0);
  const Sample& last = newest(0);
  int n = 1;
  while (n < count_) {
    const Sample& s = newest(n);
    if (static_cast<double>(last.t_us - s.t_us) > horizon_us) break;
    if (static_cast<double>(newest(n - 1).t_us - s.t_us) > max_gap_us) break;
    ++n;
  }
  return n;
}

bool VelocityTracker::resting(int n, double interval) const {
  const Sample& last = newest(0);
  // At rest: the samples of the last rest window (at least two) all within
  // rest_radius of their centre.
  const double rest_us = std::max(config_.rest_window_ms * 1000.0, config_.rest_window_frames * interval);
  int m = 2;
  while (m < n && static_cast<double>(last.t_us - newest(m).t_us) <= rest_us) ++m;
  double cx = 0, cy = 0;
  for (int i = 0; i < m; ++i) {
    cx += newest(i).x;
    cy += newest(i).y;
  }
  cx /= m;
  cy /= m;
  const double r2 = config_.rest_radius_mm * config_.rest_radius_mm;
  bool at_rest = true;
  for (int i = 0; i < m && at_rest; ++i) {
    const double dx = newest(i).x - cx, dy = newest(i).y - cy;
    at_rest = dx * dx + dy * dy <= r2;
  }
  return at_rest;
}

std::array<double, 4> VelocityTracker::slopes(int n) const {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const Sample& last = newest(0);
  // Unweighted least squares on t = age in seconds (<= 0), newest at t = 0,
  // so the slope at the newest sample is the linear coefficient. Positions
  // are taken relative to the newest sample to keep the sums small.
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0, s4 = 0;
  std::array<double, 4> b0{}, b1{}, b2{};  // per series: sum y, t*y, t^2*y
  for (int i = 0; i < n; ++i) {
    const Sample& s = newest(i);
    const double t = static_cast<double>(s.t_us - last.t_us) * 1e-6;
    const double t2 = t * t;
    s0 += 1;
    s1 += t;
    s2 += t2;
    s3 += t2 * t;
    s4 += t2 * t2;
    const std::array<double, 4> y{s.x - last.x, s.y - last.y, s.nx - last.nx, s.ny - last.ny};
    for (std::size_t k = 0; k < 4; ++k) {
      b0[k] += y[k];
      b1[k] += t * y[k];
      b2[k] += t2 * y[k];
    }
  }
  const double det1 = s0 * s2 - s1 * s1;
  if (!(std::fabs(det1) > 1e-300)) return {nan, nan, nan, nan};  // no fit: fit() reports none
  std::array<double, 4> slope{}, offset{};
  for (std::size_t k = 0; k < 4; ++k) {
    offset[k] = (s2 * b0[k] - s1 * b1[k]) / det1;
    slope[k] = (s0 * b1[k] - s1 * b0[k]) / det1;
  }
  // Residual sums of squares in mm^2 (x and y), summed from the residuals
  // themselves: the closed form y'y - c'X'y cancels badly.
  auto rss = [&](const std::array<double, 4>& c0, const std::array<double, 4>& c1, const std::array<double, 4>& c2) {
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const Sample& s = newest(i);
      const double t = static_cast<double>(s.t_us - last.t_us) * 1e-6;
      const double rx = s.x - last.x - (c0[0] + t * (c1[0] + t * c2[0]));
      const double ry = s.y - last.y - (c0[1] + t * (c1[1] + t * c2[1]));
      sum += rx * rx + ry * ry;
    }
    return sum;
  };

  using Fit = VelocityConfig::Fit;
  if (config_.fit != Fit::linear && n >= std::max(4, config_.quadratic_min_samples)) {
    // Normal equations [s0 s1 s2; s1 s2 s3; s2 s3 s4] c = b, by Cramer's rule.
    const double det = s0 * (s2 * s4 - s3 * s3) - s1 * (s1 * s4 - s3 * s2) + s2 * (s1 * s3 - s2 * s2);
    if (std::fabs(det) > 1e-300) {
      std::array<double, 4> q0{}, quad{}, q2{};
      for (std::size_t k = 0; k < 4; ++k) {
        const double c0 = (b0[k] * (s2 * s4 - s3 * s3) - s1 * (b1[k] * s4 - s3 * b2[k]) + s2 * (b1[k] * s3 - s2 * b2[k])) / det;
        const double c1 = (s0 * (b1[k] * s4 - s3 * b2[k]) - b0[k] * (s1 * s4 - s3 * s2) + s2 * (s1 * b2[k] - b1[k] * s2)) / det;
        const double c2 = (s0 * (s2 * b2[k] - b1[k] * s3) - s1 * (s1 * b2[k] - b1[k] * s2) + b0[k] * (s1 * s3 - s2 * s2)) / det;
        q0[k] = c0;
        quad[k] = c1;
        q2[k] = c2;
      }
      // F statistic of the two extra terms (x and y curvature) against the
      // quadratic's residual noise, 2(n - 3) degrees of freedom. The noise
      // floor (0.01 mm per sample, below any panel's resolution) keeps exact
      // synthetic lines from reading as curves through rounding.
      const double rss1 = rss(offset, slope, {});
      const double rss2 = std::max(rss(q0, quad, q2), n * 1e-4);
      const double f = ((rss1 - rss2) / 2) / (rss2 / (2.0 * (n - 3)));
      if (config_.fit == Fit::quadratic || f > config_.quadratic_f_min) slope = quad;
    }
  }
  return slope;
}

Velocity VelocityTracker::fit(double max_gap_us) const {
  if (count_ < std::max(2, config_.min_samples)) return {};
  const double interval = interval_us();
  const int n = fit_window(max_gap_us, interval);
  if (n < std::max(2, config_.min_samples)) return {};
  if (resting(n, interval)) return {};
  const std::array<double, 4> slope = slopes(n);
  for (double v : slope)
    if (!std::isfinite(v)) return {};
  return {slope[0], slope[1], slope[2], slope[3], n};
}

}  // namespace fandeck
