# validation/: see README.md

# The named validation checks (checks.hpp): `heavesim validate` prints them, the tests below assert them.
add_library(heavesim_checks STATIC check_row.cpp checks.cpp seven_body_checks.cpp platform_checks.cpp rig_checks.cpp rao_file_checks.cpp bem_checks.cpp)
target_include_directories(heavesim_checks PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(heavesim_checks PUBLIC heavesim_seven_body heavesim_seven_body_oracle heavesim_hydro heavesim_rig)
target_compile_definitions(heavesim_checks PRIVATE HEAVESIM_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")

# Seven-body mechanism (issue 3): the literature's closed form as an oracle.
add_library(heavesim_seven_body_oracle STATIC seven_body_closed_form.cpp)
target_include_directories(heavesim_seven_body_oracle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(heavesim_seven_body_oracle PUBLIC Eigen3::Eigen)
heavesim_add_tests(validation_seven_body_oracle
  SOURCES seven_body_oracle_test.cpp
  LIBS heavesim_seven_body_oracle)
heavesim_add_tests(validation_seven_body
  SOURCES seven_body_test.cpp
  LIBS heavesim_checks)
# `heavesim validate` (app/cmd_validate.cpp) called in-process
heavesim_add_tests(validation_cli SOURCES seven_body_cli_test.cpp LIBS heavesim_app)
target_compile_definitions(validation_cli PRIVATE HEAVESIM_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")

# Floating platform hydrodynamics (issue 4).
heavesim_add_tests(validation_hydro
  SOURCES hydro_platform_validation.cpp
  LIBS heavesim_checks)
# `heavesim hydro fit|rao|hull` (app/cmd_hydro.cpp, app/cmd_hull.cpp) called in-process
heavesim_add_tests(validation_hydro_cli SOURCES hydro_cli_test.cpp LIBS heavesim_app)
# work-precision table of validation/README.md (a program, not a test)
add_executable(seven_body_work_precision seven_body_work_precision.cpp)
target_link_libraries(seven_body_work_precision PRIVATE heavesim_seven_body)

# Randomised-corpus fuzzing of the model-file, WAMIT and GDF readers (issue 6).
heavesim_add_tests(validation_fuzz SOURCES fuzz_inputs_test.cpp LIBS heavesim_models heavesim_rig heavesim_hydro heavesim_hull_file)

# Heave compensation rig (issue 5): static balance, gas-spring law, neutral geometry, energy balance, calibration.
heavesim_add_tests(validation_rig SOURCES rig_validation_test.cpp LIBS heavesim_checks)
# The prescribed 6-DOF platform from an RAO file (issue 12).
heavesim_add_tests(validation_rao_file SOURCES rao_file_validation_test.cpp LIBS heavesim_checks)
# The rig on the hydrodynamic platform (issue 5): calm-water balance, coupled heave against the RAO;
# and the note's study 4 on the drilling semi (issue 14: four 600 s coupled runs, label slow).
heavesim_add_tests(validation_rig_hydro SOURCES rig_hydro_validation_test.cpp rig_semi_validation_test.cpp
                   LIBS heavesim_checks SLOW "RigSemiValidation.*")

# The panel solver (issue 13): VolturnUS-S mesh against the shipped WAMIT database (a program;
# its table is in validation/README.md).
add_executable(bem_volturnus bem_volturnus.cpp)
target_link_libraries(bem_volturnus PRIVATE heavesim_hydro)
target_compile_definitions(bem_volturnus PRIVATE HEAVESIM_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
# Floating hemisphere against Hulme (1982): a 2 % test at two frequencies, and the table program.
# BemChecks.VolturnusLimitsRows (the validate rows of the shipped 2538-panel mesh's limits, several CPU
# seconds) carries the label slow.
heavesim_add_tests(validation_bem SOURCES bem_hemisphere_test.cpp LIBS heavesim_checks
                   SLOW "BemChecks.VolturnusLimitsRows")
add_executable(bem_hemisphere bem_hemisphere.cpp)
target_link_libraries(bem_hemisphere PRIVATE heavesim_hydro)
