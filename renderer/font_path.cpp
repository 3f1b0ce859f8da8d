#include "renderer/font_path.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace fandeck {

namespace {

bool readable(const std::string& path) {
  std::error_code ec;
  if (path.empty() || !std::filesystem::is_regular_file(path, ec)) return false;
  std::ifstream f(path, std::ios::binary);
  return f.good();
}

std::string bold_beside(const std::string& regular) {
  const std::filesystem::path p(regular);
  if (p.filename() == "DejaVuSans.ttf") {
    const std::string bold = (p.parent_path() / "DejaVuSans-Bold.ttf").string();
    if (readable(bold)) return bold;
  }
  return regular;
}

}  // namespace

FontFiles find_fonts(const std::string& override_path) {
  std::vector<std::string> candidates;
  if (!override_path.empty()) {
    // An explicit path is the only choice: silently using another font would hide a typo.
    if (!readable(override_path)) return {};
    return {override_path, bold_beside(override_path)};
  }
  if (const char* env = std::getenv("FANDECK_FONT"); env && *env) candidates.emplace_back(env);
  const std::vector<std::string> dirs_under_share{"fonts/truetype/dejavu", "fonts/dejavu",
                                                  "fonts/TTF", "fonts/dejavu-sans-fonts"};
  std::vector<std::string> shares{"/usr/share", "/usr/local/share"};
  if (const char* xdg = std::getenv("XDG_DATA_DIRS"); xdg && *xdg) {
    std::stringstream ss(xdg);
    for (std::string dir; std::getline(ss, dir, ':');)
      if (!dir.empty()) shares.push_back(dir);
  }
  for (const auto& share : shares)
    for (const auto& sub : dirs_under_share) candidates.push_back(share + "/" + sub + "/DejaVuSans.ttf");
  for (const auto& c : candidates)
    if (readable(c)) return {c, bold_beside(c)};
  return {};
}

}  // namespace fandeck
