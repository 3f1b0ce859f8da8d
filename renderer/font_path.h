// Finding DejaVu Sans (Debian's fonts-dejavu-core) without fontconfig.
#pragma once

#include <string>

namespace fandeck {

struct FontFiles {
  std::string regular;  // empty when no font was found
  std::string bold;     // DejaVuSans-Bold.ttf beside it, else the regular one
};

// `override_path` (if not empty) is used as is when readable; otherwise the
// FANDECK_FONT environment variable, then the usual locations of
// DejaVuSans.ttf (Debian, Fedora, Arch, /usr/local, $XDG_DATA_DIRS).
FontFiles find_fonts(const std::string& override_path);

}  // namespace fandeck
