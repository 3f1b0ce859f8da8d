#include "daemon/toml_depth.h"

#include <string>
#include <vector>

namespace fandeck {

namespace {

class DepthScan {
 public:
  DepthScan(std::string_view t, int max) : t_(t), max_(max) {}

  std::uint32_t run() {
    while (i_ < t_.size() && !deep_) {
      const char c = t_[i_];
      if (c == '\n') {
        ++line_;
        ++i_;
        if (nest_.empty()) key_ = true, line_start_ = true;
        continue;
      }
      if (c == ' ' || c == '\t' || c == '\r') { ++i_; continue; }
      if (c == '#') { skip_to_eol(); continue; }
      if (key_) key_part(c); else value_part(c);
    }
    return deep_ ? line_ : 0;
  }

 private:
  void skip_to_eol() {
    while (i_ < t_.size() && t_[i_] != '\n') ++i_;
  }

  // A quoted string at i_ (any of the four kinds); counts the lines it spans.
  void skip_string() {
    const char q = t_[i_];
    const bool multi = t_.substr(i_, 3) == std::string(3, q);
    i_ += multi ? 3 : 1;
    while (i_ < t_.size()) {
      const char c = t_[i_];
      if (c == '\\' && q == '"') { i_ += 2; continue; }
      if (c == '\n') { ++line_; if (!multi) return; }
      if (c == q && (!multi || t_.substr(i_, 3) == std::string(3, q))) {
        i_ += multi ? 3 : 1;
        while (multi && i_ < t_.size() && t_[i_] == q) ++i_;  // up to two quotes end the content
        return;
      }
      ++i_;
    }
  }

  void check(int depth) {
    if (depth > max_) deep_ = true;
  }

  // A key, a dotted key or a [table] / [[array]] header.
  void key_part(char c) {
    const bool header = line_start_ && nest_.empty() && c == '[';
    line_start_ = false;
    if (header) {
      i_ += t_.substr(i_, 2) == "[[" ? 2 : 1;
      header_depth_ = 1 + count_key(']');
      check(header_depth_);
      while (i_ < t_.size() && t_[i_] == ']') ++i_;
      return;
    }
    value_depth_ = (nest_.empty() ? header_depth_ : nest_.back().depth) + 1 + count_key('=');
    check(value_depth_);
    if (i_ < t_.size() && t_[i_] == '=') ++i_;
    key_ = false;
  }

  // Dots of a key up to `stop` (outside quotes); i_ is left at stop.
  int count_key(char stop) {
    int dots = 0;
    while (i_ < t_.size() && t_[i_] != stop && t_[i_] != '\n') {
      if (t_[i_] == '"' || t_[i_] == '\'') { skip_string(); continue; }
      if (t_[i_] == '.') ++dots;
      ++i_;
    }
    return dots;
  }

  void value_part(char c) {
    if (c == '"' || c == '\'') return skip_string();
    ++i_;
    if (c == '[' || c == '{') {
      nest_.push_back({c, value_depth_ + 1});
      value_depth_ = nest_.back().depth;
      check(value_depth_);
      key_ = c == '{';
    } else if ((c == ']' || c == '}') && !nest_.empty()) {
      nest_.pop_back();
      value_depth_ = nest_.empty() ? 0 : nest_.back().depth;
    } else if (c == ',' && !nest_.empty()) {
      key_ = nest_.back().kind == '{';
      value_depth_ = nest_.back().depth;
    }
  }

  struct Level {
    char kind;  // '[' or '{'
    int depth;  // of what it holds
  };

  std::string_view t_;
  int max_;
  std::size_t i_ = 0;
  std::uint32_t line_ = 1;
  bool key_ = true, line_start_ = true, deep_ = false;
  int header_depth_ = 0, value_depth_ = 0;
  std::vector<Level> nest_;  // arrays and inline tables enclosing the position
};

}  // namespace

std::uint32_t toml_too_deep_line(std::string_view text, int max_depth) { return DepthScan(text, max_depth).run(); }

}  // namespace fandeck
