# solver/: spatial algebra, multibody kernel, constraints, integrators. Eigen and SUNDIALS only.
add_library(heavesim_solver STATIC
  model.cpp
  algorithms.cpp
  integrator.cpp
)
target_include_directories(heavesim_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(heavesim_solver PUBLIC Eigen3::Eigen heavesim_sundials)

heavesim_add_tests(solver_tests
  SOURCES tests/test_spatial.cpp tests/test_dynamics.cpp tests/test_integrator.cpp tests/random_models.cpp
  LIBS heavesim_solver)
