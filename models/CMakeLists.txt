# models/: see README.md

# Rigid drill string load (drill_string.hpp).
add_library(heavesim_drillstring STATIC drill_string.cpp)
target_include_directories(heavesim_drillstring PUBLIC ${PROJECT_SOURCE_DIR})
heavesim_add_tests(drill_string_tests SOURCES tests/test_drill_string.cpp LIBS heavesim_drillstring)

# Input files (YAML) and the multibody model-file loader.
add_library(heavesim_models STATIC yaml_input.cpp model_file.cpp)
target_include_directories(heavesim_models PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(heavesim_models PUBLIC heavesim_solver yaml-cpp)
heavesim_add_tests(models_tests SOURCES tests/test_model_file.cpp LIBS heavesim_models)

# The seven-body mechanism (issue 3): closed loops built from the generic kernel.
add_library(heavesim_seven_body STATIC seven_body.cpp)
target_include_directories(heavesim_seven_body PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(heavesim_seven_body PUBLIC heavesim_constraints)

# The heave compensation rig (issue 5): mechanism, forces, scenario.
# rig_platform.cpp: the hydrodynamic platform of the rig; it reads the bundled hydro/data
# (HEAVESIM_SOURCE_DIR at run time if set, else this source tree).
add_library(heavesim_rig STATIC rig.cpp rig_platform.cpp scenario.cpp rig_run.cpp)
target_include_directories(heavesim_rig PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(heavesim_rig PUBLIC heavesim_constraints heavesim_pneumatics heavesim_drillstring heavesim_elastic_string heavesim_models heavesim_hydro)
target_compile_definitions(heavesim_rig PRIVATE HEAVESIM_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
heavesim_add_tests(rig_tests SOURCES tests/test_rig.cpp tests/test_rig_dae.cpp tests/test_rig_elastic.cpp tests/test_scenario.cpp tests/test_run_analysis.cpp ${PROJECT_SOURCE_DIR}/solver/tests/alloc_counter.cpp LIBS heavesim_rig)

# Elastic drill string (issue 7): axial lumped-mass model, standalone OdeSystem and embeddable component.
add_library(heavesim_elastic_string STATIC elastic_string.cpp)
target_link_libraries(heavesim_elastic_string PUBLIC heavesim_drillstring heavesim_solver)
heavesim_add_tests(elastic_string_tests SOURCES tests/test_elastic_string.cpp ${PROJECT_SOURCE_DIR}/solver/tests/alloc_counter.cpp LIBS heavesim_elastic_string)
