// Painting a FanSnapshot onto a canvas.
//
// Draw order, bottom to top: background; blades in snapshot order (blades[0]
// lowest), each blade's children beneath it (so collapsed sub-blades hide
// under their parent and bloomed ones fan out from behind it); the cover last,
// on top of every blade as on the paper's closed fan; then the pivot rivets.
// Each shape casts a soft shadow on what is already drawn and has a dark inner
// edge, so overlapping blades of similar colour still read apart.
#pragma once

#include "physics/fan_snapshot.h"
#include "renderer/canvas.h"
#include "renderer/style.h"
#include "renderer/text.h"

namespace fandeck {

void paint_fan(Canvas& canvas, TextCache& text, const Style& style, const FanSnapshot& fan);

// The label colour (style.text_dark or text_light) that contrasts more with
// `fill`, by WCAG relative luminance.
Colour label_colour(const Style& style, Colour fill);

// The cover title's colour: style.cover_rim where it contrasts enough (4.5:1),
// else label_colour.
Colour title_colour(const Style& style, Colour cover);

// WCAG contrast ratio of two colours, 1 to 21.
double contrast_ratio(Colour a, Colour b);

// The cover's fill: its catalogue colour darkened by style.cover_shade.
Colour cover_fill(const Style& style, Colour rgb);

}  // namespace fandeck
