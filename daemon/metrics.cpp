#include "daemon/metrics.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include <prometheus/counter.h>
#include <prometheus/gauge.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>
#include <prometheus/text_serializer.h>

#ifndef FANDECK_VERSION
#define FANDECK_VERSION "unknown"
#endif

namespace fandeck {

using prometheus::BuildCounter;
using prometheus::BuildGauge;
using prometheus::BuildHistogram;

struct Metrics::Registry {
  prometheus::Registry reg;
  prometheus::Family<prometheus::Counter>& touches =
      BuildCounter().Name("fandeck_touches_total").Help("Fingers put down on the table").Register(reg);
  prometheus::Family<prometheus::Counter>& gestures =
      BuildCounter().Name("fandeck_gestures_total").Help("Gestures recognised, by type").Register(reg);
  prometheus::Family<prometheus::Counter>& frames =
      BuildCounter().Name("fandeck_frames_presented_total").Help("Frames drawn and presented").Register(reg);
  prometheus::Family<prometheus::Histogram>& frame_time =
      BuildHistogram().Name("fandeck_frame_seconds").Help("Time to draw and present one frame").Register(reg);
  prometheus::Family<prometheus::Histogram>& latency =
      BuildHistogram().Name("fandeck_input_to_present_seconds")
          .Help("From a touch's kernel timestamp to the present that shows it").Register(reg);
  prometheus::Family<prometheus::Counter>& added =
      BuildCounter().Name("fandeck_touchscreens_added_total").Help("Touchscreens that appeared").Register(reg);
  prometheus::Family<prometheus::Counter>& removed =
      BuildCounter().Name("fandeck_touchscreens_removed_total").Help("Touchscreens that went away").Register(reg);
  prometheus::Family<prometheus::Counter>& reloads =
      BuildCounter().Name("fandeck_config_reloads_total").Help("Configuration reloads, by result").Register(reg);
  prometheus::Family<prometheus::Counter>& errors =
      BuildCounter().Name("fandeck_errors_total").Help("Errors, by kind").Register(reg);
  prometheus::Family<prometheus::Gauge>& uptime =
      BuildGauge().Name("fandeck_uptime_seconds").Help("Seconds since the daemon started").Register(reg);
  prometheus::Family<prometheus::Gauge>& build =
      BuildGauge().Name("fandeck_build_info").Help("The running build (value 1)").Register(reg);
  // Frames take milliseconds; latency tens of them.
  const prometheus::Histogram::BucketBoundaries frame_buckets{0.001, 0.002, 0.004, 0.008, 0.016, 0.033, 0.066, 0.133};
  const prometheus::Histogram::BucketBoundaries latency_buckets{0.004, 0.008, 0.016, 0.025, 0.033, 0.05, 0.066, 0.1, 0.2, 0.5};
  prometheus::Histogram& frame_h = frame_time.Add({}, frame_buckets);
  prometheus::Histogram& latency_h = latency.Add({}, latency_buckets);
};

Metrics::Metrics(std::int64_t start_us) : r_(std::make_unique<Registry>()), start_us_(start_us) {
  // Every series exists from the start, so a fleet sees zeros, not gaps.
  r_->touches.Add({});
  r_->frames.Add({});
  r_->added.Add({});
  r_->removed.Add({});
  for (const char* result : {"applied", "failed"}) r_->reloads.Add({{"result", result}});
  r_->build.Add({{"version", FANDECK_VERSION}}).Set(1);
}

Metrics::~Metrics() = default;

void Metrics::touch_down() { r_->touches.Add({}).Increment(); }
void Metrics::gesture(GestureType type) { r_->gestures.Add({{"type", std::string(to_string(type))}}).Increment(); }
void Metrics::frame_presented(double s) {
  r_->frames.Add({}).Increment();
  r_->frame_h.Observe(s);
}
void Metrics::input_to_present(double s) { r_->latency_h.Observe(s); }
void Metrics::touchscreen_added() { r_->added.Add({}).Increment(); }
void Metrics::touchscreen_removed() { r_->removed.Add({}).Increment(); }
void Metrics::reload(bool applied) { r_->reloads.Add({{"result", applied ? "applied" : "failed"}}).Increment(); }
void Metrics::error(std::string_view kind) { r_->errors.Add({{"kind", std::string(kind)}}).Increment(); }

std::string Metrics::exposition(std::int64_t now_us) {
  r_->uptime.Add({}).Set(static_cast<double>(now_us - start_us_) / 1e6);
  return prometheus::TextSerializer().Serialize(r_->reg.Collect());
}

bool Metrics::write_file(const std::string& path, std::int64_t now_us, std::string* why) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << exposition(now_us);
    out.flush();
    if (!out) {
      if (why) *why = tmp + ": " + std::strerror(errno);
      error("metrics_file");
      return false;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    if (why) *why = path + ": " + std::strerror(errno);
    std::remove(tmp.c_str());
    error("metrics_file");
    return false;
  }
  return true;
}

}  // namespace fandeck
