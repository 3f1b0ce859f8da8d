find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(fandeck_catch_main OBJECT main.cpp)
target_link_libraries(fandeck_catch_main PUBLIC Catch2::Catch2)

# fandeck_add_test(NAME SOURCES... LIBS libs...): one Catch2 binary, its test
# cases registered with CTest one by one. Tests find their data through
# FANDECK_TRACES (tests/traces) and FANDECK_SOURCE_DIR.
function(fandeck_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE fandeck_catch_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    FANDECK_TRACES="${PROJECT_SOURCE_DIR}/tests/traces"
    FANDECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FANDECK_BINARY_DIR="${PROJECT_BINARY_DIR}"
    FANDECK_BIN="$<TARGET_FILE:fandeck>")
  catch_discover_tests(${name} TEST_PREFIX "${name}: ")
endfunction()

add_subdirectory(tools)

# One folder of tests per stage, each owned with its stage.
foreach(area physics gestures renderer daemon kiosk umock fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
