fandeck_add_test(test-gestures
  SOURCES test_transitions.cpp test_recognizer.cpp test_velocity.cpp
  LIBS fandeck_gestures)
