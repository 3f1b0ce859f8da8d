// TUIO 1.1 out: each touch frame as one OSC bundle over UDP, through liblo
// (TouchDesigner, Unity, Kivy and Ventuz read it):
//
//   /tuio/2Dcur source fandeck@HOST
//   /tuio/2Dcur alive s...            the session ids of the fingers down
//   /tuio/2Dcur set s x y X Y m       per finger: position on the screen,
//                                     normalised, velocity (per second) and
//                                     acceleration (its magnitude's change per second)
//   /tuio/2Dcur fseq f                increasing
//
// Session ids are never reused (a tracking id is); palms are not cursors.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include <glm/vec2.hpp>

#include "gestures/touch_frame.h"

namespace fandeck {

class TuioSender {
 public:
  // `target` is "host:port"; throws std::runtime_error("...") when it is not.
  // `instance`: the table's index, named in the source when above 0.
  explicit TuioSender(const std::string& target, int instance = 0);
  ~TuioSender();
  TuioSender(const TuioSender&) = delete;
  TuioSender& operator=(const TuioSender&) = delete;

  // `screen(c)`: the contact's position on the screen, normalised.
  template <class Map>
  void send(const TouchFrame& frame, Map screen) {
    begin(frame.t_us);
    for (const Contact& c : frame.contacts)
      if (!c.palm) cursor(c, screen(c), frame.t_us);
    finish();
  }
  bool ok() const { return errors_ == 0; }

 private:
  struct Cursor {
    std::int32_t session = 0;
    glm::vec2 at{0, 0}, velocity{0, 0};
    float acceleration = 0;
    std::int64_t t_us = 0;
    bool seen = false;
  };
  void begin(std::int64_t t_us);
  void cursor(const Contact& c, glm::vec2 at, std::int64_t t_us);
  void finish();

  void* address_;  // lo_address
  std::string source_;
  std::map<std::int32_t, Cursor> cursors_;  // by contact id
  std::int32_t next_session_ = 1, fseq_ = 0;
  int errors_ = 0;
};

}  // namespace fandeck
