# app/: the heavesim command line. One file per subcommand (cmd_*.cpp), dispatched in main.cpp.
add_executable(heavesim main.cpp common.cpp cmd_run.cpp cmd_dynamics.cpp cmd_validate.cpp)
target_compile_definitions(heavesim PRIVATE HEAVESIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(heavesim PRIVATE heavesim_models heavesim_solver Boost::program_options nlohmann_json::nlohmann_json)
target_link_libraries(heavesim PRIVATE heavesim_seven_body)  # cmd_validate.cpp

heavesim_add_tests(cli_tests SOURCES tests/test_cli.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE HEAVESIM_EXE="$<TARGET_FILE:heavesim>")
add_dependencies(cli_tests heavesim)
