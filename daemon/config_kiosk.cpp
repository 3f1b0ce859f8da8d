// The kiosk's sections of fandeck.toml: [kiosk].
#include "daemon/config_reader.h"

namespace fandeck::config_reader {

namespace {

void absolute_path(Section& s, std::string_view key, std::string& out) {
  if (s.string(key, out) && !out.empty() && out[0] != '/')
    throw Fault{s.line(key), s.key_name(key) + ": must be an absolute path"};
}

}  // namespace

void read_kiosk(Section& root, KioskSettings& k) {
  const toml::table* t = root.table("kiosk");
  if (!t) return;
  Section s(*t, "kiosk");
  constexpr double week = 7 * 24 * 3600;
  s.number("attract_after_s", k.attract_after_s, 0, week);
  absolute_path(s, "attract_recording", k.attract_recording);
  s.number("blank_after_s", k.blank_after_s, 0, week);
  absolute_path(s, "metrics_file", k.metrics_file);
  s.finish();
}

}  // namespace fandeck::config_reader
