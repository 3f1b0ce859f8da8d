# The fandeck executable: event sources, the MT decoder, config, main loop,
# gesture->intent binding, control socket, systemd integration.
pkg_check_modules(LIBEVDEV REQUIRED IMPORTED_TARGET libevdev)
pkg_check_modules(LIBINPUT REQUIRED IMPORTED_TARGET libinput)
pkg_check_modules(LIBUDEV REQUIRED IMPORTED_TARGET libudev)
pkg_check_modules(MTDEV REQUIRED IMPORTED_TARGET mtdev)
pkg_check_modules(LIBLO REQUIRED IMPORTED_TARGET liblo)
pkg_check_modules(LIBSYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(prometheus-cpp CONFIG REQUIRED)  # Debian: prometheus-cpp-dev

# Everything but main() lives in the library, so tests link the real code.
add_library(fandeck_daemon STATIC
  input_device.cpp
  recording.cpp
  evemu.cpp
  libinput_record.cpp
  libinput_record_device.cpp
  libinput_record_write.cpp
  record_stream.cpp
  yaml_tree.cpp
  protocol_a.cpp
  mt_decoder.cpp
  frame_json.cpp
  evdev_source.cpp
  libinput_seat.cpp
  commands_input.cpp
  commands_record.cpp
  live_input.cpp
  cli_input.cpp
  gesture_json.cpp
  replay_clock.cpp
  commands_gestures.cpp
  commands_kiosk.cpp
  binding.cpp
  table.cpp
  rotation.cpp
  attract.cpp
  calibrate.cpp
  calibrate_live.cpp
  metrics.cpp
  tuio.cpp
  settings.cpp
  fan_layout.cpp
  snapshot_json.cpp
  replay.cpp
  run.cpp
  run_schedule.cpp
  run_sources.cpp
  run_tables.cpp
  run_display.cpp
  run_display_draw.cpp
  outputs.cpp
  touchscreen_route.cpp
  run_control.cpp
  commands_pipeline.cpp
)
target_include_directories(fandeck_daemon PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fandeck_daemon PUBLIC
  fandeck_gestures fandeck_physics fandeck_renderer
  PkgConfig::LIBEVDEV PkgConfig::LIBINPUT PkgConfig::LIBUDEV PkgConfig::MTDEV
  PkgConfig::LIBSYSTEMD yaml-cpp nlohmann_json::nlohmann_json CLI11::CLI11 prometheus-cpp::core PkgConfig::LIBLO)

# DRM connector names for [[table]] output = "HDMI-A-1" on KMSDRM (optional:
# without libdrm, outputs are named as SDL names them, or by index).
pkg_check_modules(LIBDRM IMPORTED_TARGET libdrm)
if(LIBDRM_FOUND)
  target_link_libraries(fandeck_daemon PRIVATE PkgConfig::LIBDRM)
  target_compile_definitions(fandeck_daemon PRIVATE FANDECK_HAVE_LIBDRM=1)
endif()

# The bundled tour recordings for `fandeck demo` (scene 0, then the tour): found in the source tree
# when run from a build, under <datadir>/fandeck once installed.
target_compile_definitions(fandeck_daemon PRIVATE
  FANDECK_VERSION="${PROJECT_VERSION}"
  FANDECK_SOURCE_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  FANDECK_INSTALLED_DATA="${CMAKE_INSTALL_FULL_DATADIR}/fandeck")
install(FILES data/tour.yml data/tour-scene0.yml fandeck-tuio.conf DESTINATION ${CMAKE_INSTALL_DATADIR}/fandeck)

add_executable(fandeck main.cpp)
target_link_libraries(fandeck PRIVATE fandeck_daemon)
install(TARGETS fandeck RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Kiosk pieces: configuration, control socket, signals, sd_notify.
pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)
target_sources(fandeck_daemon PRIVATE
  config.cpp
  config_kiosk.cpp
  config_tables.cpp
  toml_depth.cpp
  control.cpp
  control_command.cpp
  control_signals.cpp
  notify.cpp
)
target_link_libraries(fandeck_daemon PRIVATE PkgConfig::TOMLPLUSPLUS)
