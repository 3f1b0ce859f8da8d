// A file written for one test and removed after it.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace fandeck::test {

struct TempFile {
  std::string path, text;
  TempFile(const std::string& ext, std::string content) : text(std::move(content)) {
    static int n = 0;
    path = "/tmp/fandeck-hostile-" + std::to_string(::getpid()) + "-" + std::to_string(n++) + ext;
    std::ofstream(path, std::ios::binary) << text;
  }
  ~TempFile() { std::remove(path.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
};

}  // namespace fandeck::test
