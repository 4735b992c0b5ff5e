# app/: the heavesim command line. One file per subcommand (cmd_*.cpp), dispatched in main.cpp.
add_executable(heavesim main.cpp)
target_link_libraries(heavesim PRIVATE heavesim_solver Boost::program_options nlohmann_json::nlohmann_json)
