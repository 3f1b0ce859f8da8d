# fandeck-make-tour: regenerates daemon/data/tour.yml (not installed).
add_executable(fandeck-make-tour make_tour.cpp)
target_link_libraries(fandeck-make-tour PRIVATE fandeck_daemon)
