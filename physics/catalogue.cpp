#include "physics/catalogue.h"

#include <algorithm>

namespace fandeck {

namespace {
struct Family {
  const char* label;
  Rgb base;
  const char* shades[8];
};

// Shade names are our own inventions in the style of paint-store cards.
const Family kFamilies[] = {
    {"Reds", {178, 34, 34}, {"Rose Quartz", "Coral Reef", "Poppy Field", "Pillar Box", "Brick Kiln", "Cranberry", "Oxblood", "Merlot Cellar"}},
    {"Oranges", {230, 115, 25}, {"Apricot Whip", "Peach Blossom", "Marigold", "Tangerine Dream", "Pumpkin Patch", "Burnt Sienna", "Copper Kettle", "Rust Belt"}},
    {"Yellows", {235, 190, 35}, {"Lemon Chiffon", "Buttercup", "Daffodil", "Sunflower", "Mustard Seed", "Saffron Thread", "Old Gold", "Harvest Ochre"}},
    {"Greens", {60, 140, 60}, {"Pistachio", "Spring Meadow", "Fern Gully", "Sage Leaf", "Basil", "Forest Floor", "Hunter Green", "Pine Shadow"}},
    {"Teals", {20, 130, 130}, {"Sea Glass", "Aqua Mist", "Lagoon", "Peacock Feather", "Teal Harbour", "Deep Lake", "Spruce Water", "Abyssal"}},
    {"Blues", {40, 90, 180}, {"Powder Sky", "Cornflower", "Hydrangea", "Harbour Blue", "Cobalt Tile", "Denim Wash", "Navy Peacoat", "Midnight Ink"}},
    {"Violets", {110, 60, 160}, {"Lavender Haze", "Lilac Bloom", "Wisteria", "Amethyst", "Heather Moor", "Royal Plum", "Aubergine", "Blackberry"}},
    {"Pinks", {220, 90, 150}, {"Ballet Slipper", "Candy Floss", "Peony", "Flamingo", "Raspberry Sorbet", "Fuchsia", "Magenta Velvet", "Berry Crush"}},
    {"Browns", {130, 85, 50}, {"Sand Dune", "Latte Foam", "Caramel", "Toffee", "Chestnut", "Cocoa Bean", "Walnut Grain", "Espresso"}},
    {"Neutrals", {190, 175, 150}, {"Linen", "Oatmeal", "Mushroom", "Putty", "Stone Wall", "Driftwood", "Taupe", "Umber Earth"}},
    {"Greys", {128, 128, 132}, {"Cloud Nine", "Silver Lining", "Pebble", "Dove Wing", "Slate Roof", "Pewter", "Gunmetal", "Charcoal"}},
    {"Whites", {235, 232, 222}, {"Chalk", "Ivory Tower", "Eggshell", "Porcelain", "Alabaster", "Cotton Sheet", "Antique Lace", "Parchment"}},
};

// Shade k of 8: from a tint of the base (k = 0) through the base to a shade.
Rgb shade(Rgb base, int k) {
  const float f = -0.6f + 1.2f * k / 7.0f;  // < 0 toward white, > 0 toward black
  Rgb out;
  for (int c = 0; c < 3; ++c) {
    const float v = f < 0 ? base[c] + (255 - base[c]) * -f : base[c] * (1 - 0.75f * f);
    out[c] = static_cast<std::uint8_t>(std::clamp(v + 0.5f, 0.0f, 255.0f));
  }
  return out;
}
}  // namespace

Catalogue demo_catalogue() {
  Catalogue cat{"Paint colours", {}};
  for (const Family& f : kFamilies) {
    Category c{f.label, f.base, {}};
    for (int k = 0; k < 8; ++k) c.subs.push_back({f.shades[k], shade(f.base, k)});
    cat.categories.push_back(std::move(c));
  }
  return cat;
}

}  // namespace fandeck
