# models/: see README.md

# Rigid drill string load (drill_string.hpp).
add_library(heavesim_drillstring STATIC drill_string.cpp)
target_include_directories(heavesim_drillstring PUBLIC ${PROJECT_SOURCE_DIR})
heavesim_add_tests(drill_string_tests SOURCES tests/test_drill_string.cpp LIBS heavesim_drillstring)
