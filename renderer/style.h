// Style: colours and proportions of the drawing. Defaults are the product look;
// tests and the daemon may override single fields.
#pragma once

#include <cstdint>

#include <glm/vec2.hpp>

namespace fandeck {

struct Colour {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Colour&, const Colour&) = default;
};

struct Style {
  Colour background_top{0x30, 0x34, 0x3b};
  Colour background_bottom{0x16, 0x18, 0x1c};
  float vignette = 0.30f;           // darkening at the corners, 0 = none

  // Blade outline: a tapered, rounded wedge. Its width at the pivot is this
  // fraction of the tip width, which is also the tip corners' rounding.
  float pivot_width_ratio = 0.34f;
  float outline_px = 1.3f;          // dark inner edge so overlapping blades read apart
  float outline_alpha = 0.42f;
  float shadow_alpha = 0.34f;       // soft drop shadow cast on what lies below
  float shadow_blur_px = 7.0f;
  glm::vec2 shadow_offset{2.0f, 3.5f};
  // The viewer's left-to-right on the canvas: labels turn half a turn when
  // their blade points against it. A panel mounted turned turns it.
  glm::vec2 reading_right{1.0f, 0.0f};

  // The cover: its own colour darkened by this factor, trimmed at the edge and
  // by an inset line in the rim colour, with a bold title.
  float cover_shade = 0.55f;
  float cover_rim_inset_px = 5.0f;
  Colour cover_rim{0xe3, 0xc7, 0x8a};
  float cover_rim_alpha = 0.7f;

  Colour text_dark{0x1c, 0x1e, 0x22};  // label colour: whichever of the two
  Colour text_light{0xfb, 0xfa, 0xf6}; // contrasts more with the blade
  float label_size_ratio = 0.36f;   // label pixel size / blade tip width
  float title_size_ratio = 0.42f;   // cover title pixel size / cover tip width
  float label_min_px = 9.0f;
  float label_max_px = 42.0f;

  Colour rivet{0xcf, 0xd3, 0xd9};      // drawn at the pivot of attached blades
  Colour touch{0xff, 0xc4, 0x3a};      // overlay touch points

  friend bool operator==(const Style&, const Style&) = default;  // the GPU path's caches follow it
};

}  // namespace fandeck
