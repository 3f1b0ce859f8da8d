// PresentLatency: input-to-present latency of the presented frames. Each
// sample is the age of the oldest touch event a frame reflects, from the
// event's kernel timestamp (CLOCK_MONOTONIC) to just after SDL_RenderPresent
// returned. Kept as a fixed histogram (no allocation per sample), read by
// the overlay, `fandeck ctl state` and the kiosk's metrics.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>

namespace fandeck {

class PresentLatency {
 public:
  static constexpr double kBucketMs = 0.25;  // bucket width
  static constexpr int kBuckets = 800;       // 0 to 200 ms; the last bucket holds everything later

  void record(double ms) {
    if (!(ms >= 0)) ms = 0;  // a clock step (or NaN) counts as no latency, never as a crash
    const int i = std::min(kBuckets - 1, static_cast<int>(ms / kBucketMs));
    ++counts_[static_cast<std::size_t>(i)];
    ++total_;
  }
  std::uint64_t count() const { return total_; }
  // The q-quantile (0..1) in ms, to the middle of its bucket; negative when empty.
  double quantile(double q) const {
    if (total_ == 0) return -1;
    const auto want = static_cast<std::uint64_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(total_ - 1)) + 1;
    std::uint64_t seen = 0;
    for (int i = 0; i < kBuckets; ++i) {
      seen += counts_[static_cast<std::size_t>(i)];
      if (seen >= want) return (i + 0.5) * kBucketMs;
    }
    return (kBuckets - 0.5) * kBucketMs;
  }
  double p50() const { return quantile(0.50); }
  double p99() const { return quantile(0.99); }
  const std::array<std::uint64_t, kBuckets>& buckets() const { return counts_; }

 private:
  std::array<std::uint64_t, kBuckets> counts_{};
  std::uint64_t total_ = 0;
};

}  // namespace fandeck
