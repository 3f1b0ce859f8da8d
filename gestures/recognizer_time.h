#pragma once
// Time helpers shared by the recogniser's files.
#include <algorithm>
#include <cstdint>

namespace fandeck::recognizer_time {

// Config milliseconds to microseconds, bounded (0 to ~31 years) so that a
// wild setting cannot overflow; check() reports such settings.
inline std::int64_t ms(std::int64_t v) { return std::clamp<std::int64_t>(v, 0, 1'000'000'000'000) * 1000; }

}  // namespace fandeck::recognizer_time
