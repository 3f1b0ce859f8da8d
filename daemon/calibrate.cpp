#include "daemon/calibrate.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "daemon/commands.h"
#include "daemon/config.h"

namespace fandeck {

std::vector<glm::dvec2> taps(const std::vector<TouchFrame>& frames) {
  struct Sum {
    glm::dvec2 at{0, 0};
    int n = 0;
  };
  std::map<std::int32_t, Sum> down;
  std::vector<glm::dvec2> out;
  for (const TouchFrame& f : frames)
    for (const Contact& c : f.contacts) {
      if (c.palm) continue;
      if (c.state == ContactState::up) {
        auto it = down.find(c.id);
        if (it != down.end() && it->second.n > 0 && !c.cancelled) out.push_back(it->second.at / double(it->second.n));
        if (it != down.end()) down.erase(it);
        continue;
      }
      Sum& s = down[c.id];
      s.at += glm::dvec2{c.nx, c.ny};
      ++s.n;
    }
  return out;
}

namespace {

// Solves the 3x3 system m x = v by Cramer's rule; false when singular.
bool solve3(const double m[3][3], const double v[3], double x[3]) {
  auto det = [](const double a[3][3]) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  const double d = det(m);
  if (std::abs(d) < 1e-12) return false;
  for (int k = 0; k < 3; ++k) {
    double a[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) a[i][j] = j == k ? v[i] : m[i][j];
    x[k] = det(a) / d;
  }
  return true;
}

}  // namespace

std::optional<Calibration> fit(const std::vector<glm::dvec2>& touched, SurfaceSize surface) {
  const std::size_t n = std::min(touched.size(), calibration_targets.size());
  if (n < 3) return std::nullopt;
  // Normal equations of [x y 1] [a b c]' = target x (and the same for y).
  double m[3][3] = {}, vx[3] = {}, vy[3] = {};
  for (std::size_t i = 0; i < n; ++i) {
    const double row[3] = {touched[i].x, touched[i].y, 1};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m[r][c] += row[r] * row[c];
      vx[r] += row[r] * calibration_targets[i].x;
      vy[r] += row[r] * calibration_targets[i].y;
    }
  }
  double abc[3], def[3];
  if (!solve3(m, vx, abc) || !solve3(m, vy, def)) return std::nullopt;
  Calibration c;
  c.matrix = {abc[0], abc[1], abc[2], def[0], def[1], def[2]};
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2 t = touched[i];
    const double ex = (c.matrix[0] * t.x + c.matrix[1] * t.y + c.matrix[2] - calibration_targets[i].x) * surface.width_mm;
    const double ey = (c.matrix[3] * t.x + c.matrix[4] * t.y + c.matrix[5] - calibration_targets[i].y) * surface.height_mm;
    sum += ex * ex + ey * ey;
  }
  c.residual_mm = std::sqrt(sum / static_cast<double>(n));
  return c;
}

std::string to_json(const Calibration& c) {
  nlohmann::ordered_json j;
  j["matrix"] = c.matrix;
  j["residual_mm"] = std::round(c.residual_mm * 1000) / 1000;
  return j.dump();
}

namespace {

std::string numbers(const Calibration& c, const char* sep) {
  std::ostringstream s;
  s.precision(6);
  for (std::size_t i = 0; i < 6; ++i) s << (i ? sep : "") << std::fixed << c.matrix[i];
  return s.str();
}

}  // namespace

std::string udev_line(const Calibration& c) {
  return "ENV{LIBINPUT_CALIBRATION_MATRIX}=\"" + numbers(c, " ") + "\"";
}

bool write_calibration(const std::string& path, const Calibration& c, std::string* error) {
  std::string text;
  if (std::ifstream in(path); in) {
    std::stringstream s;
    s << in.rdbuf();
    text = s.str();
  }
  const std::string line = "calibration = [" + numbers(c, ", ") + "]";
  // The key in the [touch] section, replaced; else the section gains it.
  static const std::regex section(R"((^|\n)\[touch\][ \t]*(#[^\n]*)?(\n|$))");
  static const std::regex key(R"((^|\n)[ \t]*calibration[ \t]*=[^\n]*)");
  std::smatch sec;
  if (!std::regex_search(text, sec, section)) {
    text += (text.empty() || text.back() == '\n' ? "" : "\n") + std::string("\n[touch]\n") + line + "\n";
  } else {
    const std::size_t body = static_cast<std::size_t>(sec.position(0) + sec.length(0));
    // The next section header, or the end.
    std::size_t next = body < text.size() && text[body] == '[' ? body : text.find("\n[", body);
    next = next == std::string::npos ? text.size() : next + (text[next] == '\n');
    std::string part = text.substr(body, next - body);
    std::smatch k;
    if (std::regex_search(part, k, key)) part.replace(k.position(0), k.length(0), k[1].str() + line);
    else part = line + "\n" + part;
    text = text.substr(0, body) + part + text.substr(next);
  }
  const ConfigLoad check = parse_config(text, path);
  if (!check) {
    if (error) *error = check.error + " (the file is left as it was)";
    return false;
  }
  const std::string tmp = path + ".fandeck-new";
  std::ofstream(tmp) << text;
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec && error) *error = path + ": " + ec.message();
  return !ec;
}

int calibrate_replay(const InputArgs& input, const std::string& write_path, std::ostream& out, std::ostream& err) {
  Recording rec;
  std::vector<TouchFrame> frames;
  DecoderOptions dopt;
  try {
    rec = open_recording(input, dopt);
    frames = decode_all(rec.device, rec.events, dopt);
  } catch (const InputError& e) {
    err << e.what() << '\n';
    return exit_bad_input;
  }
  const std::vector<glm::dvec2> t = taps(frames);
  if (t.size() < calibration_targets.size()) {
    err << input.path << ": " << t.size() << " taps; calibration needs " << calibration_targets.size() << "\n";
    return exit_bad_input;
  }
  SurfaceSize mm{};
  for (const TouchFrame& f : frames)
    for (const Contact& c : f.contacts)
      if (c.nx > 0.05 && c.ny > 0.05) mm = {c.x_mm / c.nx, c.y_mm / c.ny};
  const auto c = fit(t, mm);
  if (!c) {
    err << input.path << ": the taps do not determine a calibration (too close together)\n";
    return exit_bad_input;
  }
  out << to_json(*c) << '\n';
  if (write_path.empty()) return exit_ok;
  std::string why;
  if (!write_calibration(write_path, *c, &why)) {
    err << why << '\n';
    return exit_failure;
  }
  return exit_ok;
}

}  // namespace fandeck
