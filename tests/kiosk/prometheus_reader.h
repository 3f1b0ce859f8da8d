// A strict reader of the Prometheus text exposition format (version 0.0.4)
// for tests: every line must be a HELP, a TYPE or a sample of the family
// last typed; names and labels must be well formed, values numbers;
// histograms must have cumulative buckets ending in +Inf equal to _count.
// Throws std::runtime_error("line N: reason") on the first violation.
#pragma once

#include <cmath>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fandeck::test {

struct Exposition {
  std::map<std::string, std::string> types;   // family -> counter | gauge | histogram | ...
  std::map<std::string, double> samples;      // `name{labels}` as written -> value
  double value(const std::string& series) const {
    auto it = samples.find(series);
    if (it == samples.end()) throw std::runtime_error("no series " + series);
    return it->second;
  }
};

inline double parse_value(const std::string& v) {
  if (v == "+Inf") return INFINITY;
  if (v == "-Inf") return -INFINITY;
  if (v == "NaN") return NAN;
  std::size_t used = 0;
  const double d = std::stod(v, &used);
  if (used != v.size()) throw std::invalid_argument(v);
  return d;
}

inline Exposition read_exposition(const std::string& text) {
  static const std::regex help(R"(# HELP ([a-zA-Z_:][a-zA-Z0-9_:]*) (.*))");
  static const std::regex type(R"(# TYPE ([a-zA-Z_:][a-zA-Z0-9_:]*) (counter|gauge|histogram|summary|untyped))");
  static const std::regex sample(
      R"(([a-zA-Z_:][a-zA-Z0-9_:]*)(\{([a-zA-Z_][a-zA-Z0-9_]*="([^"\\\n]|\\[\\"n])*"(,[a-zA-Z_][a-zA-Z0-9_]*="([^"\\\n]|\\[\\"n])*")*,?)?\})? (\S+)( -?[0-9]+)?)");
  static const std::regex le(R"re(le="([^"]*)")re");
  Exposition e;
  std::string family, line;
  std::set<std::string> typed;
  std::map<std::string, double> last_bucket;  // histogram series (labels less le) -> last cumulative count
  std::istringstream in(text);
  int n = 0;
  if (text.empty() || text.back() != '\n') throw std::runtime_error("the exposition must end with a newline");
  auto fail = [&](const std::string& why) { throw std::runtime_error("line " + std::to_string(n) + ": " + why); };
  while (std::getline(in, line)) {
    ++n;
    std::smatch m;
    if (line.rfind("# HELP ", 0) == 0) {
      if (!std::regex_match(line, m, help)) fail("bad HELP");
      continue;
    }
    if (line.rfind("# TYPE ", 0) == 0) {
      if (!std::regex_match(line, m, type)) fail("bad TYPE");
      family = m[1];
      if (!typed.insert(family).second) fail("second TYPE for " + family);
      e.types[family] = m[2];
      continue;
    }
    if (line.empty() || line[0] == '#') fail("unexpected line '" + line + "'");
    if (!std::regex_match(line, m, sample)) fail("not a sample: '" + line + "'");
    const std::string name = m[1], labels = m[2];
    const std::string kind = e.types.count(family) ? e.types[family] : "";
    const bool ok_name = name == family || (kind == "histogram" && (name == family + "_bucket" || name == family + "_sum" ||
                                                                    name == family + "_count"));
    if (!ok_name) fail(name + " is not of the family typed last (" + family + ")");
    double v;
    try { v = parse_value(m[7]); } catch (...) { fail("bad value '" + m[7].str() + "'"); }
    const std::string series = name + labels;
    if (!e.samples.emplace(series, v).second) fail("duplicate series " + series);
    if (kind == "counter" && (v < 0 || name.size() < 6 || name.substr(name.size() - 6) != "_total"))
      fail("a counter is named *_total and never negative: " + series);
    if (name == family + "_bucket") {
      std::smatch b;
      if (!std::regex_search(labels, b, le)) fail("a bucket without le");
      const std::string key = name + std::regex_replace(labels, le, "");
      if (last_bucket.count(key) && v < last_bucket[key]) fail("buckets are not cumulative");
      last_bucket[key] = v;
    }
  }
  // Every histogram series: a +Inf bucket equal to its _count, and a _sum.
  for (const auto& [series, v] : e.samples) {
    const std::size_t at = series.find("_count");
    if (at == std::string::npos || !e.types.count(series.substr(0, at)) || e.types.at(series.substr(0, at)) != "histogram") continue;
    const std::string fam = series.substr(0, at), labels = series.substr(at + 6);
    const std::string inf = fam + "_bucket" + (labels.empty() ? std::string("{le=\"+Inf\"}") : labels.substr(0, labels.size() - 1) + ",le=\"+Inf\"}");
    if (!e.samples.count(inf) || e.samples.at(inf) != v) throw std::runtime_error(series + " differs from its +Inf bucket");
    if (!e.samples.count(fam + "_sum" + labels)) throw std::runtime_error(series + " has no _sum");
  }
  return e;
}

}  // namespace fandeck::test
