# The UI physics engine and the fan deck on it. GLM and the standard library only.
find_package(glm REQUIRED)
add_library(fandeck_physics INTERFACE)
target_include_directories(fandeck_physics INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(fandeck_physics INTERFACE glm::glm)
