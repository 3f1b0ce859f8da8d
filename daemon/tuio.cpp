#include "daemon/tuio.h"

#include <lo/lo.h>
#include <unistd.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include <glm/geometric.hpp>

namespace fandeck {

TuioSender::TuioSender(const std::string& target, int instance) {
  const auto colon = target.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == target.size())
    throw std::runtime_error("expected host:port, got \"" + target.substr(0, 64) + "\"");
  const std::string host = target.substr(0, colon), port = target.substr(colon + 1);
  address_ = lo_address_new_with_proto(LO_UDP, host.c_str(), port.c_str());
  if (!address_) throw std::runtime_error("cannot address " + target);
  char name[256] = "localhost";
  gethostname(name, sizeof name - 1);
  // TUIO 1.1's source is application[:instance]@address: a second table is fandeck:1.
  source_ = std::string("fandeck") + (instance > 0 ? ":" + std::to_string(instance) : "") + "@" + name;
}

TuioSender::~TuioSender() { lo_address_free(static_cast<lo_address>(address_)); }

void TuioSender::begin(std::int64_t) {
  for (auto& [id, c] : cursors_) c.seen = false;
}

void TuioSender::cursor(const Contact& c, glm::vec2 at, std::int64_t t_us) {
  if (c.state == ContactState::up) return;  // gone from the alive list
  auto [it, fresh] = cursors_.try_emplace(c.id);
  Cursor& k = it->second;
  if (fresh || c.state == ContactState::down) {
    k = Cursor{next_session_++, at, {0, 0}, 0, t_us, true};
    return;
  }
  const double dt = static_cast<double>(t_us - k.t_us) / 1e6;
  if (dt > 0) {
    const glm::vec2 v = (at - k.at) / static_cast<float>(dt);
    k.acceleration = static_cast<float>((glm::length(v) - glm::length(k.velocity)) / dt);
    k.velocity = v;
  }
  k.at = at;
  k.t_us = t_us;
  k.seen = true;
}

void TuioSender::finish() {
  for (auto it = cursors_.begin(); it != cursors_.end();) it = it->second.seen ? std::next(it) : cursors_.erase(it);
  lo_bundle b = lo_bundle_new(LO_TT_IMMEDIATE);
  auto add = [&](lo_message m) { lo_bundle_add_message(b, "/tuio/2Dcur", m); };
  lo_message source = lo_message_new();
  lo_message_add_string(source, "source");
  lo_message_add_string(source, source_.c_str());
  add(source);
  lo_message alive = lo_message_new();
  lo_message_add_string(alive, "alive");
  for (auto& [id, k] : cursors_) lo_message_add_int32(alive, k.session);
  add(alive);
  for (auto& [id, k] : cursors_) {
    lo_message set = lo_message_new();
    lo_message_add_string(set, "set");
    lo_message_add_int32(set, k.session);
    for (float v : {k.at.x, k.at.y, k.velocity.x, k.velocity.y, k.acceleration}) lo_message_add_float(set, v);
    add(set);
  }
  lo_message fseq = lo_message_new();
  lo_message_add_string(fseq, "fseq");
  lo_message_add_int32(fseq, ++fseq_);
  add(fseq);
  if (lo_send_bundle(static_cast<lo_address>(address_), b) < 0) ++errors_;
  lo_bundle_free_recursive(b);
}

}  // namespace fandeck
