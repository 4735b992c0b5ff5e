# validation/: see README.md

# Seven-body mechanism (issue 3): the literature's closed form as an oracle.
add_library(heavesim_seven_body_oracle STATIC seven_body_closed_form.cpp)
target_include_directories(heavesim_seven_body_oracle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(heavesim_seven_body_oracle PUBLIC Eigen3::Eigen)
heavesim_add_tests(validation_seven_body_oracle
  SOURCES seven_body_oracle_test.cpp
  LIBS heavesim_seven_body_oracle)
heavesim_add_tests(validation_seven_body
  SOURCES seven_body_test.cpp
  LIBS heavesim_seven_body heavesim_seven_body_oracle)

# Floating platform hydrodynamics (issue 4).
heavesim_add_tests(validation_hydro
  SOURCES hydro_platform_validation.cpp
  LIBS heavesim_hydro)
