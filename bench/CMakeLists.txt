# bench-<what>: programs that measure and print one JSON object on stdout.
# No test asserts a time; these are run by hand or by .ci/run's bench step.
foreach(area physics gestures decode read fan replay render soak)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
