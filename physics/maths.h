// The engine's few numeric basics, defined once: pi and finiteness.
#pragma once

#include <cmath>

#include <glm/vec2.hpp>

namespace fandeck {

inline constexpr float kPi = 3.14159265358979323846f;
inline constexpr float kTwoPi = 2 * kPi;

inline bool finite(float v) { return std::isfinite(v); }
inline bool finite(double v) { return std::isfinite(v); }
inline bool finite(glm::vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

// A programming error (an out-of-range particle, a NaN rest length, a
// constraint id of the wrong kind): an assertion failure in debug and
// sanitizer builds, std::invalid_argument otherwise. Never a silent no-op.
[[noreturn]] void misuse(const char* what, const char* detail = "");

}  // namespace fandeck
