#include "daemon/outputs.h"

#include <SDL.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstring>
#include <sstream>

#ifdef FANDECK_HAVE_LIBDRM
#include <xf86drm.h>
#include <xf86drmMode.h>
#endif

namespace fandeck {

namespace {

// The connected connectors of one card, as SDL's KMSDRM driver adds them
// (KMSDRM_InitDisplays: resource order, connected with modes).
std::vector<std::string> connected_connectors(int card) {
  std::vector<std::string> names;
#ifdef FANDECK_HAVE_LIBDRM
  const std::string path = "/dev/dri/card" + std::to_string(card);
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return names;
  if (drmModeRes* res = drmModeGetResources(fd)) {
    for (int i = 0; i < res->count_connectors; ++i) {
      drmModeConnector* c = drmModeGetConnector(fd, res->connectors[i]);
      if (!c) continue;
      if (c->connection == DRM_MODE_CONNECTED && c->count_modes > 0) {
        const char* type = drmModeGetConnectorTypeName(c->connector_type);
        names.push_back(std::string(type ? type : "Unknown") + "-" + std::to_string(c->connector_type_id));
      }
      drmModeFreeConnector(c);
    }
    drmModeFreeResources(res);
  }
  ::close(fd);
#else
  (void)card;
#endif
  return names;
}

// SDL opens the first card with a connected connector (get_driindex).
std::vector<std::string> kmsdrm_connectors() {
  for (int card = 0; card < 16; ++card)
    if (auto names = connected_connectors(card); !names.empty()) return names;
  return {};
}

}  // namespace

std::vector<Output> list_outputs() {
  std::vector<Output> out;
  const char* driver = SDL_GetCurrentVideoDriver();
  const std::vector<std::string> connectors =
      driver && std::strcmp(driver, "KMSDRM") == 0 ? kmsdrm_connectors() : std::vector<std::string>{};
  const int n = SDL_GetNumVideoDisplays();
  for (int i = 0; i < n; ++i) {
    Output o;
    o.index = i;
    if (const char* name = SDL_GetDisplayName(i)) o.name = name;
    if (i < static_cast<int>(connectors.size())) o.connector = connectors[static_cast<std::size_t>(i)];
    SDL_DisplayMode mode;
    if (SDL_GetDesktopDisplayMode(i, &mode) == 0) o.width = mode.w, o.height = mode.h;
    out.push_back(o);
  }
  return out;
}

int find_output(const TableSettings& t, const std::vector<Output>& outputs, std::string* why) {
  for (const Output& o : outputs) {
    if (t.output.empty() ? o.index == t.output_index : (o.connector == t.output || o.name == t.output)) return o.index;
  }
  if (why) {
    *why = (t.output.empty() ? "display " + std::to_string(t.output_index) : "output \"" + t.output + "\"") +
           " is not connected (outputs: " + (outputs.empty() ? "none" : describe(outputs)) + ")";
  }
  return -1;
}

std::string describe(const std::vector<Output>& outputs) {
  std::ostringstream s;
  for (const Output& o : outputs) {
    if (o.index) s << ", ";
    s << o.index << " \"" << (o.connector.empty() ? o.name : o.connector) << "\" " << o.width << "x" << o.height;
  }
  return s.str();
}

}  // namespace fandeck
