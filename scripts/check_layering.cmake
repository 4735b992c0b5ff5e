# Fails when a lower layer includes a higher one.
#   solver/            : Eigen and SUNDIALS only, no file I/O
#   hydro/, pneumatics/: solver/ (hydro/io and pneumatics/io may read files)
#   models/            : solver/, hydro/, pneumatics/; its rooms, lowest first:
#     models/input/      : solver/, hydro/ (readers only: model files, the hull description)
#     models/string/     : solver/
#     models/seven_body/ : solver/
#     models/vessel/     : solver/, hydro/ (knows nothing of the rig)
#     models/rig/        : all of the above
#     models/scenario    : all of the above
#   app/               : everything (of validation/, the checks library: validation/checks.hpp)
set(rules
  "solver|hydro/|pneumatics/|models/|app/|validation/|yaml-cpp|nlohmann|fstream|iostream|cstdio"
  "hydro|pneumatics/|models/|app/|validation/"
  "pneumatics|hydro/|models/|app/|validation/"
  "models|app/|validation/"
  "models/input|pneumatics/|models/string/|models/seven_body/|models/vessel/|models/rig/|models/scenario"
  "models/string|hydro/|pneumatics/|models/input/|models/seven_body/|models/vessel/|models/rig/|models/scenario"
  "models/seven_body|hydro/|pneumatics/|models/input/|models/string/|models/vessel/|models/rig/|models/scenario"
  "models/vessel|pneumatics/|models/input/|models/string/|models/seven_body/|models/rig/|models/scenario"
  "models/rig|models/seven_body/|models/scenario")
set(bad "")
foreach(rule IN LISTS rules)
  string(REPLACE "|" ";" parts "${rule}")
  list(POP_FRONT parts dir)
  list(JOIN parts "|" forbidden)
  file(GLOB_RECURSE files "${SRC}/${dir}/*.hpp" "${SRC}/${dir}/*.cpp")
  foreach(f IN LISTS files)
    # unit tests of a layer may use test helpers, but not higher layers
    file(STRINGS "${f}" lines REGEX "^[ \t]*#[ \t]*include")
    foreach(l IN LISTS lines)
      if(dir STREQUAL "solver" AND f MATCHES "/tests/")
        if(l MATCHES "(hydro/|pneumatics/|models/|app/)")
          list(APPEND bad "${f}: ${l}")
        endif()
      elseif(l MATCHES "[<\"](${forbidden})")
        # the unit tests of a room of models/ may use the test helpers of the layers below it
        if(NOT (dir MATCHES "^models/" AND f MATCHES "/tests/" AND l MATCHES "[<\"](solver|hydro|pneumatics)/tests/"))
          list(APPEND bad "${f}: ${l}")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()
if(bad)
  list(JOIN bad "\n" msg)
  message(FATAL_ERROR "layering violations:\n${msg}")
endif()
message(STATUS "layering: ok")
