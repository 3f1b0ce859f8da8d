# TouchFrames in, gestures out. Depends on nothing but the standard library.
add_library(fandeck_gestures INTERFACE)
target_include_directories(fandeck_gestures INTERFACE ${PROJECT_SOURCE_DIR})
