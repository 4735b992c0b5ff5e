# solver/: spatial algebra, multibody kernel, constraints, integrators. Eigen and SUNDIALS only.
add_library(heavesim_solver STATIC
  model.cpp
  algorithms.cpp
  ode_system.cpp
  integrator.cpp
  sparse_jacobian.cpp
  multibody_system.cpp
  format.cpp
  statistics.cpp
  spectral.cpp
  sundials_vector_ops.cpp
)
# bitwise the same element-wise arithmetic as SUNDIALS' serial vectors: no fused multiply-adds
set_source_files_properties(sundials_vector_ops.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_include_directories(heavesim_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(heavesim_solver PUBLIC Eigen3::Eigen heavesim_sundials)

heavesim_add_tests(solver_tests
  SOURCES tests/test_spatial.cpp tests/test_dynamics.cpp tests/test_integrator.cpp tests/test_format.cpp tests/test_no_alloc.cpp tests/alloc_counter.cpp tests/random_models.cpp
  LIBS heavesim_solver)

# Closed kinematic loops and DAE integration (issue 3): loop-closure constraints, the IDA driver,
# constrained multibody systems as ODE (multipliers + Baumgarte) and as stabilised index-2 DAE.
add_library(heavesim_constraints STATIC dae.cpp constraints.cpp constrained_system.cpp)
target_link_libraries(heavesim_constraints PUBLIC heavesim_solver)
heavesim_add_tests(constraint_tests
  SOURCES tests/test_constraints_dae.cpp tests/test_constraints.cpp tests/alloc_counter.cpp tests/random_models.cpp
  LIBS heavesim_constraints)

# Sparse stiff integration (issue 7): CSC patterns, CPR coloring, CVODE BDF + KLU, RK4 stability estimate.
heavesim_add_tests(sparse_integrator_tests SOURCES tests/test_sparse_integrator.cpp LIBS heavesim_solver)

# Statistics for irregular seas and Welch's PSD (issue 12): pure functions, closed-form tests.
heavesim_add_tests(statistics_tests SOURCES tests/test_statistics.cpp LIBS heavesim_solver)
