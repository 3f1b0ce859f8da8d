// The mocked-device tests' main: re-executes itself under
// libumockdev-preload (in a private mount namespace with its own /run,
// where it may make one), so a plain `ctest` or a hand run just works.
// Under AddressSanitizer the ASan runtime must come first in LD_PRELOAD, or
// it refuses to start; it is found among the loaded objects and put there.
// Where the preload library is missing, the tests run and skip, saying why.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <link.h>
#include <sched.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace {

std::string asan_runtime() {
  std::string found;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* out) {
        if (info->dlpi_name && std::strstr(info->dlpi_name, "libasan.so")) *static_cast<std::string*>(out) = info->dlpi_name;
        return 0;
      },
      &found);
  return found;
}

// libudev wants /run/udev/data for devices present at start; a private
// /run lets the harness write it without touching the machine's.
const char* private_run() {
  if (geteuid() != 0) return "not root: no private /run for libudev's database";
  if (unshare(CLONE_NEWNS) != 0) return "unshare(CLONE_NEWNS) failed: no private /run";
  if (mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0 ||
      mount("tmpfs", "/run", "tmpfs", 0, "mode=0755") != 0)
    return "cannot mount a private /run";
  return "private";
}

bool listing(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], "--list", 6) == 0) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (!std::getenv("FANDECK_UMOCK_CHILD") && !listing(argc, argv)) {
    setenv("FANDECK_UMOCK_CHILD", "1", 1);
    const std::string preload = FANDECK_UMOCK_PRELOAD;
    if (access(preload.c_str(), R_OK) != 0) {
      setenv("FANDECK_UMOCK_UNAVAILABLE", (preload + " is missing (apt-get install umockdev)").c_str(), 1);
    } else {
      setenv("FANDECK_UMOCK_RUN", private_run(), 1);
      std::string list = preload;
      if (const std::string asan = asan_runtime(); !asan.empty()) list = asan + ":" + list;
      if (const char* old = std::getenv("LD_PRELOAD"); old && *old) list += std::string(":") + old;
      setenv("LD_PRELOAD", list.c_str(), 1);
      execv("/proc/self/exe", argv);
      setenv("FANDECK_UMOCK_UNAVAILABLE", ("cannot re-execute under " + preload).c_str(), 1);
    }
  }
  return Catch::Session().run(argc, argv);
}
