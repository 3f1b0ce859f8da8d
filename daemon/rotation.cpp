#include "daemon/rotation.h"

namespace fandeck {

std::array<double, 6> Rotation::to_logical() const {
  // The picture turned clockwise on the panel: the logical top-left corner
  // lies at the panel's top-right for 90, so a panel point (x, y) is the
  // logical point (y, 1 - x).
  switch (degrees) {
    case 90: return {0, 1, 0, -1, 0, 1};
    case 180: return {-1, 0, 1, 0, -1, 1};
    case 270: return {0, -1, 1, 1, 0, 0};
    default: return {1, 0, 0, 0, 1, 0};
  }
}

glm::vec2 Rotation::on_output(glm::vec2 p, int w, int h) const {
  const float W = static_cast<float>(w), H = static_cast<float>(h);
  switch (degrees) {
    case 90: return {W - p.y, p.x};   // logical is H wide, W high
    case 180: return {W - p.x, H - p.y};
    case 270: return {p.y, H - p.x};
    default: return p;
  }
}

namespace {

void turn(BladeSnapshot& b, Rotation r, int w, int h) {
  b.pivot = r.on_output(b.pivot, w, h);
  b.tip = r.on_output(b.tip, w, h);
  b.angle_deg += static_cast<float>(r.degrees);  // clockwise on a y-down screen, as the picture turns
  if (b.angle_deg >= 360) b.angle_deg -= 360;
  for (BladeSnapshot& c : b.children) turn(c, r, w, h);
}

}  // namespace

FanSnapshot on_output(const FanSnapshot& logical, Rotation r, int w, int h) {
  FanSnapshot s = logical;
  if (r.degrees == 0) return s;
  turn(s.cover, r, w, h);
  for (BladeSnapshot& b : s.blades) turn(b, r, w, h);
  for (BladeSnapshot& b : s.leaving) turn(b, r, w, h);
  return s;
}

Overlay on_output(const Overlay& logical, Rotation r, int w, int h) {
  Overlay o = logical;
  for (OverlayTouch& t : o.touches) t.pos = r.on_output(t.pos, w, h);
  return o;
}

Style on_output(const Style& upright, Rotation r) {
  Style s = upright;
  const auto dir = [&](glm::vec2 v) { return r.on_output(v, 0, 0) - r.on_output({0, 0}, 0, 0); };
  s.shadow_offset = dir(upright.shadow_offset);
  s.reading_right = dir(upright.reading_right);
  return s;
}

std::array<double, 6> compose(const std::array<double, 6>& m1, const std::array<double, 6>& m0) {
  return {m1[0] * m0[0] + m1[1] * m0[3], m1[0] * m0[1] + m1[1] * m0[4], m1[0] * m0[2] + m1[1] * m0[5] + m1[2],
          m1[3] * m0[0] + m1[4] * m0[3], m1[3] * m0[1] + m1[4] * m0[4], m1[3] * m0[2] + m1[4] * m0[5] + m1[5]};
}

}  // namespace fandeck
