// The kiosk's sections of fandeck.toml: [kiosk], [tuio].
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

void read_tuio(Section& root, TuioSettings& tu) {
  const toml::table* t = root.table("tuio");
  if (!t) return;
  Section s(*t, "tuio");
  if (s.string("target", tu.target) && !tu.target.empty()) {
    const auto colon = tu.target.rfind(':');
    const std::string port = colon == std::string::npos ? "" : tu.target.substr(colon + 1);
    const bool number = !port.empty() && port.size() <= 5 && port.find_first_not_of("0123456789") == std::string::npos;
    if (colon == 0 || !number || std::stoi(port) < 1 || std::stoi(port) > 65535)
      throw Fault{s.line("target"), "tuio.target: expected \"host:port\" with a port from 1 to 65535, got \"" +
                                        tu.target.substr(0, 64) + "\""};
  }
  s.finish();
}

}  // namespace fandeck::config_reader
