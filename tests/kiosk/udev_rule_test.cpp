// A lint for udev/70-fandeck.rules, since udevadm verify only exists from
// systemd 254 and Debian 12 has 252: every rule line is a comma-separated
// list of KEY{attr}OP"value", labels and gotos pair up, the name sorts
// where it must, and the commented calibration example is a valid rule too.
#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string rule_file = FANDECK_SOURCE_DIR "/udev/70-fandeck.rules";

std::vector<std::string> read_lines() {
  std::ifstream in(rule_file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

// Splits on ", " outside quotes; false if a token is not KEY OP "value".
bool valid_rule(const std::string& line, std::vector<std::string>& keys) {
  static const std::regex token(
      R"re(^(ACTION|SUBSYSTEM|SUBSYSTEMS|KERNEL|KERNELS|DRIVERS|TAG|TAGS|GROUP|OWNER|MODE|)re"
      R"re(SYMLINK|GOTO|LABEL|RUN|IMPORT|PROGRAM|RESULT|OPTIONS|NAME|DEVPATH|)re"
      R"re((ENV|ATTR|ATTRS)\{[A-Za-z0-9_]+\})(==|!=|=|\+=|-=|:=)"[^"]*"$)re");
  std::string cur;
  bool quoted = false;
  std::vector<std::string> tokens;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"') quoted = !quoted;
    if (!quoted && c == ',') {
      tokens.push_back(cur);
      cur.clear();
      if (i + 1 >= line.size() || line[i + 1] != ' ') return false;
      ++i;
      continue;
    }
    cur += c;
  }
  tokens.push_back(cur);
  if (quoted) return false;
  for (const auto& t : tokens) {
    std::smatch m;
    if (!std::regex_match(t, m, token)) return false;
    keys.push_back(t);
  }
  return true;
}

}  // namespace

TEST_CASE("udev rule: sorts after 60-input-id and before 73-seat-late") {
  const std::string name = "70-fandeck.rules";
  CHECK(name > "60-input-id.rules");
  CHECK(name < "73-seat-late.rules");
  CHECK(std::ifstream(rule_file).good());
}

TEST_CASE("udev rule: every line is well formed and gives touchscreens to fandeck") {
  std::set<std::string> labels, gotos;
  bool touchscreen_match = false, grants = false, uaccess = false;
  int rules = 0;
  for (const std::string& line : read_lines()) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> keys;
    INFO(line);
    REQUIRE(valid_rule(line, keys));
    ++rules;
    for (const auto& k : keys) {
      if (k.rfind("LABEL=", 0) == 0) labels.insert(k.substr(6));
      if (k.rfind("GOTO=", 0) == 0) gotos.insert(k.substr(5));
      if (k == R"(ENV{ID_INPUT_TOUCHSCREEN}!="1")") touchscreen_match = true;
      if (k == R"(GROUP="fandeck")") grants = true;
      if (k == R"(TAG+="uaccess")") uaccess = true;
    }
  }
  CHECK(rules >= 5);
  CHECK(labels == gotos);
  CHECK(touchscreen_match);
  CHECK(grants);
  CHECK(uaccess);
}

TEST_CASE("udev rule: the calibration example is a valid rule with six numbers") {
  const std::string marker = "# ATTRS{";
  int examples = 0;
  for (const std::string& line : read_lines()) {
    if (line.rfind(marker, 0) != 0) continue;
    ++examples;
    const std::string rule = line.substr(2);
    std::vector<std::string> keys;
    INFO(rule);
    REQUIRE(valid_rule(rule, keys));
    const std::regex matrix(R"re(^ENV\{LIBINPUT_CALIBRATION_MATRIX\}="(\S+) (\S+) (\S+) (\S+) (\S+) (\S+)"$)re");
    bool found = false;
    for (const auto& k : keys) {
      std::smatch m;
      if (std::regex_match(k, m, matrix)) {
        found = true;
        for (int i = 1; i <= 6; ++i) CHECK_NOTHROW(std::stod(m[i].str()));
      }
    }
    CHECK(found);
  }
  CHECK(examples == 1);
}

TEST_CASE("udev rule: says what to restart after a calibration change") {
  std::ifstream in(rule_file);
  std::stringstream text;
  text << in.rdbuf();
  CHECK(text.str().find("udevadm trigger --subsystem-match=input --action=change") !=
        std::string::npos);
  CHECK(text.str().find("systemctl restart fandeck") != std::string::npos);
}
