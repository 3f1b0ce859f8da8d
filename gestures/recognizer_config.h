// Every threshold of the recogniser, in millimetres and milliseconds.
//
// Defaults start from the published phone values and are scaled for a
// table-sized screen (a 55" 16:9 table is 1218 x 685 mm, ~1.6 px/mm at
// 1080p; IR frames report at 38-100 Hz with 0.3-1 mm of noise). Sources:
// Android ViewConfiguration / GestureDetector, Flutter gestures/constants.dart,
// Chromium gesture_configuration.cc, libinput's touchpad tap and hold code,
// Microsoft's touch targeting guidelines (see /work/shared/notes/GESTURES.md).
// 1 Android dp = 1/160 in = 0.159 mm; a Flutter logical pixel is the same on
// Android.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fandeck {

struct VelocityConfig {
  // Android and Flutter fit over 100 ms; at 38 Hz that is 3-4 samples,
  // Flutter's bare minimum, so the horizon also spans `horizon_frames`
  // measured frame intervals, up to `max_horizon_ms`.
  double horizon_ms = 100;
  double horizon_frames = 8;
  double max_horizon_ms = 220;
  // A gap longer than this between samples means the finger stopped
  // (Android/Flutter ASSUME_POINTER_STOPPED 40 ms; at 38 Hz that is 1.5
  // frames, so also `stop_gap_frames` intervals).
  double stop_gap_ms = 40;
  double stop_gap_frames = 2.5;
  // Longer gap allowed before the release itself: some controllers delay
  // the UP (Chromium's kAssumePointerUpStoppedTimeMs = 80). At slow panels
  // 5 frames: the last move can precede the lift by a (jittered, long)
  // frame and the up follow the delay by another.
  double up_gap_ms = 80;
  double up_gap_frames = 5;
  // The finger is at rest, velocity zero, when the samples of the last
  // rest window all lie within rest_radius of their centre. 1.5 mm is 5
  // sigma of 0.3 mm panel noise; over 50 ms it reads motion slower than
  // ~60 mm/s as rest, far below a flick. Three frames at slow panels.
  double rest_radius_mm = 1.5;
  double rest_window_ms = 50;
  double rest_window_frames = 3;
  // The report interval that scales the horizon and gaps is the median of
  // the contact's own recent sample intervals, capped here: the slowest
  // panels report at 38 Hz (26 ms), so a longer interval is a finger that
  // reported no motion, not the panel's rate.
  double max_interval_ms = 30;
  // The polynomial fitted to the samples. quadratic is Android's and
  // Flutter's default: it follows a finger accelerating into the release
  // but its slope has 4x the noise of a linear fit (48 vs 12 sigma^2/N over
  // the horizon squared), which at 0.3 mm noise breaks 3 degrees of
  // direction. adaptive fits both and keeps the quadratic only when its
  // curvature is significant (F statistic of the extra term above
  // quadratic_f_min, i.e. the finger really accelerates), else the linear.
  enum class Fit : std::uint8_t { linear, quadratic, adaptive };
  Fit fit = Fit::adaptive;
  double quadratic_f_min = 30;
  int quadratic_min_samples = 6;
  int min_samples = 3;  // Flutter's _minSampleSize
  friend bool operator==(const VelocityConfig&, const VelocityConfig&) = default;
};

struct RecognizerConfig {
  // Movement that makes a touch a drag. Android 8 dp = 1.3 mm, Flutter
  // kTouchSlop 18 lp = 2.9 mm, Windows 2.7 mm. A standing user's finger on
  // a table rolls more and IR frames are noisier, so 4 mm (Flutter's 18 lp
  // at 96/in is 4.8 mm).
  double touch_slop_mm = 4.0;
  // Max distance between the two taps' landings. Android DOUBLE_TAP_SLOP and
  // Flutter kDoubleTapSlop 100 dp = 15.9 mm; table targets are larger and
  // the second tap lands looser: 20 mm.
  double double_tap_slop_mm = 20.0;
  // First tap's lift to second tap's landing, Android's definition:
  // DOUBLE_TAP_TIMEOUT 300 ms, DOUBLE_TAP_MIN_TIME 40 ms (rejects bounce
  // and IR-frame dropouts that split one touch in two).
  std::int64_t double_tap_ms = 300;
  std::int64_t double_tap_min_ms = 40;
  // Android 400 ms, Flutter and Chromium 500 ms. Resting hands on a table
  // trigger false long presses (touchegg #408), so the longer one.
  std::int64_t long_press_ms = 500;
  // A touch held longer than this and lifted is no tap (Chromium
  // max_touch_down_duration_for_click 800 ms); matters where no long press
  // is bound.
  std::int64_t tap_max_ms = 800;
  // Two contacts on one part resting this long become a hold (libinput's
  // touchpad hold gesture, DEFAULT_GESTURE_HOLD_TIMEOUT 180 ms). Moving the
  // pair past the slop begins the hold at once.
  std::int64_t hold2_ms = 180;
  // Release speed that makes a flick. Android/Flutter 50 dp/s = 8 mm/s is
  // any motion at all on a table; old Chromium Aura's 550 px/s = 145 mm/s
  // at 96/in is a toss, so 150 mm/s. Speeds are clamped to the maximum:
  // Android 8000 dp/s = 1.27 m/s is too slow for an arm sweep across a
  // table (Chromium allows 17000 px/s = 4.5 m/s), so 4 m/s.
  double min_flick_mm_s = 150;
  double max_flick_mm_s = 4000;
  VelocityConfig velocity;
  friend bool operator==(const RecognizerConfig&, const RecognizerConfig&) = default;
};

// What is wrong with a configuration, one message per setting, named as
// the fields are ("touch_slop_mm must be > 0"); empty when it is usable.
std::vector<std::string> check(const RecognizerConfig& config);

}  // namespace fandeck
