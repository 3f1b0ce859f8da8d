// A guard run before toml++: toml++ bounds the nesting of arrays and inline
// tables but not of dotted keys (`a.b.c...` recurses once per part), so a
// 64 KiB file of one long key overflows the stack. This scan measures the
// depth a document would reach without building anything.
#pragma once

#include <cstdint>
#include <string_view>

namespace fandeck {

// Deeper than any fandeck configuration needs (3), far shallower than what
// toml++ can recurse through safely.
constexpr int max_toml_depth = 32;

// The line of the first key or value nested deeper than `max_depth`
// (table header parts + dotted key parts + enclosing arrays and inline
// tables), or 0 if none is.
std::uint32_t toml_too_deep_line(std::string_view text, int max_depth = max_toml_depth);

}  // namespace fandeck
