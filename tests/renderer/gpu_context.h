// The GPU tests' renderer: the GPU path under SDL's offscreen video driver
// (Mesa's llvmpipe where there is no GPU). Where no GL context can be made
// the test prints "SKIPPED: ..." with the reason (CTest reports it skipped).
#pragma once

#include <stdlib.h>

#include <memory>
#include <string>

#include <catch2/catch.hpp>

#include "renderer/renderer.h"

namespace fandeck::test {

inline std::unique_ptr<Renderer> gpu_offscreen(int w, int h, Style style = {}) {
  setenv("SDL_VIDEODRIVER", "offscreen", 0);
  RendererOptions o;
  o.backend = Backend::gpu;
  o.width = w, o.height = h;
  o.style = style;
  std::string why;
  auto r = Renderer::create(o, &why);
  if (!r) WARN("SKIPPED: no GL context: " << why);
  return r;
}

inline std::unique_ptr<Renderer> cpu_offscreen(int w, int h, Style style = {}) {
  RendererOptions o;
  o.width = w, o.height = h;
  o.style = style;
  auto r = Renderer::create(o);
  REQUIRE(r);
  return r;
}

}  // namespace fandeck::test
