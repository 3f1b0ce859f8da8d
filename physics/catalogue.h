// Catalogue: the fan deck's content: categories (one blade each) with a label and a colour,
// each with sub-categories (the blades that bloom from it).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace fandeck {

using Rgb = std::array<std::uint8_t, 3>;

struct Swatch {
  std::string label;  // UTF-8
  Rgb rgb{255, 255, 255};
  friend bool operator==(const Swatch&, const Swatch&) = default;
};

struct Category {
  std::string label;
  Rgb rgb{255, 255, 255};
  std::vector<Swatch> subs;
  friend bool operator==(const Category&, const Category&) = default;
};

struct Catalogue {
  std::string title;  // printed on the cover
  std::vector<Category> categories;
  friend bool operator==(const Catalogue&, const Catalogue&) = default;
};

// 12 paint-colour families x 8 named shades, light to dark.
Catalogue demo_catalogue();

}  // namespace fandeck
