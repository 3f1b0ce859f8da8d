// The label cache holds what it shows, not the room it was offered: a
// blade's room changes with every stretch of its rod (bench-soak grew by
// megabytes a day when each room was a new mask).
#include <catch2/catch.hpp>

#include "renderer/font_path.h"
#include "renderer/text.h"

using namespace fandeck;

namespace {

TextCache& cache() {
  static TextCache c(find_fonts(""));
  if (!c.available()) FAIL("no DejaVuSans.ttf found: install fonts-dejavu-core");
  return c;
}

}  // namespace

TEST_CASE("a label that fits is rasterised once, whatever room each frame offers", "[text]") {
  TextCache& text = cache();
  const TextMask* m = text.get("Burnt Sienna", 20, false, 0);
  REQUIRE(m);
  const int w = m->w, advance = m->advance;
  const std::size_t held = text.mask_count();
  for (int room = advance; room < 1'000'000; room = room * 5 / 4 + 8) {
    const TextMask* again = text.get("Burnt Sienna", 20, false, room / 8 * 8 + 8);
    REQUIRE(again);
    CHECK(again->w == w);
  }
  CHECK(text.mask_count() == held);
}

TEST_CASE("a label too long for its room is cut with an ellipsis to fit, one mask per cut", "[text]") {
  TextCache& text = cache();
  const TextMask* whole = text.get("Magenta Velvet", 20, false, 0);
  REQUIRE(whole);
  const int full = whole->advance;
  const std::size_t before = text.mask_count();
  int shown = 0;
  for (int room = full - 1; room >= 16; --room) {
    const TextMask* m = text.get("Magenta Velvet", 20, false, room);
    if (!m) break;  // not even one letter and the ellipsis fit
    CHECK(m->advance <= room);
    CHECK(m->advance < full);
    ++shown;
  }
  CHECK(shown > 0);
  // Every room from the full width down asked once: at most one mask per
  // code point cut off ("Magenta Velvet" has 14), not one per room.
  CHECK(text.mask_count() - before <= 14);
  // And asked again, nothing new.
  const std::size_t after = text.mask_count();
  for (int room = full - 1; room >= 16; --room) text.get("Magenta Velvet", 20, false, room);
  CHECK(text.mask_count() == after);
}
