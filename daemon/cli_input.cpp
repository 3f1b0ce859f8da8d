#include "daemon/cli_input.h"

#include <cstdio>
#include <fstream>
#include <iostream>

namespace fandeck {

void add_input_args(CLI::App* cmd, InputArgs& a) {
  cmd->add_option("FILE", a.path, "libinput record YAML or evemu recording")->required();
  cmd->add_option("--desc", a.desc, "evemu .desc file of a split recording (FILE holds the events)");
  cmd->add_option("--surface-mm", a.surface,
                  "physical size WxH in mm, for devices that report resolution 0");
}

bool parse_size(const std::string& s, double& w, double& h) {
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%lf%c%lf%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X'))
    return false;
  return w > 0 && h > 0 && w < 1e5 && h < 1e5;
}

bool write_recording_file(const Recording& rec, const std::string& out_path) {
  if (out_path == "-") {
    write_libinput_record(rec, std::cout);
    return true;
  }
  std::ofstream file(out_path);
  if (file) write_libinput_record(rec, file);
  if (!file.flush()) std::cerr << out_path << ": cannot write\n";
  return static_cast<bool>(file);
}

int finish(const Recording& rec, const char* kept) {
  if (!rec.damage) return 0;
  std::cerr << *rec.damage << " (" << kept << " the events before it)\n";
  return 2;
}

Recording open_recording(const InputArgs& a, DecoderOptions& options) {
  if (!a.surface.empty() &&
      !parse_size(a.surface, options.surface_mm.width_mm, options.surface_mm.height_mm))
    throw InputError("--surface-mm", "must be WxH in millimetres, got '" + a.surface + "'");
  options.source = a.path;
  return read_recording(a.path, a.desc);
}

}  // namespace fandeck
