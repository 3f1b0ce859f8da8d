// Painting a FanSnapshot onto a canvas.
//
// Draw order, bottom to top: background; blades in snapshot order (blades[0]
// lowest), each blade's children beneath it (so collapsed sub-blades hide
// under their parent and bloomed ones fan out from behind it); the cover last,
// on top of every blade as on the paper's closed fan; then the pivot rivets.
// Each shape casts a soft shadow on what is already drawn and has a dark inner
// edge, so overlapping blades of similar colour still read apart.
#pragma once

#include <string>

#include "renderer/blade_shape.h"
#include "renderer/canvas.h"
#include "renderer/draw_list.h"
#include "renderer/style.h"
#include "renderer/text.h"

namespace fandeck {

void paint_fan(Canvas& canvas, TextCache& text, const Style& style, const DrawList& list);

// The parts of one shape, also used to rasterise the GPU path's cached layers.
struct Rim {  // the cover's trim
  float inset;
  Colour colour;
  float alpha;
};
// The soft shadow of `shape` moved by style.shadow_offset, except where the
// shape's own body will cover it.
void paint_shadow(Canvas& canvas, const BladeShape& shape, const Style& style);
// The body with its antialiased edge and outline band (or the cover's rim).
void paint_body(Canvas& canvas, const BladeShape& s, Colour fill, const Style& style, const Rim* rim);
// The label along the axis, turned to read upright, clipped inside the edge.
void paint_label(Canvas& canvas, TextCache& text, const Style& style, const BladeShape& s,
                 const std::string& label, Colour fill, bool title);
void paint_rivet(Canvas& canvas, const Style& style, const Rivet& k);
// The fill of an item: its own colour, or the cover's shade of it.
Colour item_fill(const Style& style, const DrawItem& it);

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
