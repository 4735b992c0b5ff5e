# pneumatics/: gas spring (polytropic and thermal), seal friction, stroke end stops, active heave
# compensator, inclined-cylinder statics. Pure force models; see README.md.
add_library(heavesim_pneumatics STATIC
  checks.cpp
  gas_spring.cpp
  gas_thermal.cpp
  seal_friction.cpp
  end_stop.cpp
  active_compensator.cpp
  inclined_cylinder.cpp
)
target_include_directories(heavesim_pneumatics PUBLIC ${PROJECT_SOURCE_DIR})

heavesim_add_tests(pneumatics_tests
  SOURCES tests/test_gas_spring.cpp tests/test_gas_thermal.cpp tests/test_seal_friction.cpp tests/test_end_stop.cpp
          tests/test_active_compensator.cpp tests/test_inclined_cylinder.cpp tests/test_no_allocation.cpp ${PROJECT_SOURCE_DIR}/solver/tests/alloc_counter.cpp
  LIBS heavesim_pneumatics)

# the force models in time integrations (needs the kernel's integrators)
heavesim_add_tests(pneumatics_dynamics_tests
  SOURCES tests/test_dynamics.cpp
  LIBS heavesim_pneumatics heavesim_solver)
