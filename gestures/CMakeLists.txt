# TouchFrames in, gestures out. Depends on nothing but the standard library.
add_library(fandeck_gestures STATIC
  gesture.cpp
  recognizer.cpp
  recognizer_config.cpp
  recognizer_transition.cpp
  velocity_tracker.cpp)
target_include_directories(fandeck_gestures PUBLIC ${PROJECT_SOURCE_DIR})
