# Run as a test (cmake -DSOURCE_DIR=... -P CheckLayers.cmake): the include
# rules of docs/ARCHITECTURE.md, "Layers".
#  - learner/ is pure: no networking, database, logging or server headers.
#  - a server/ folder includes only server/ folders of lower layers (and its
#    own files). One line below per layer, lowest first; a folder missing
#    from the table is an error, so a new folder must be given its place.
# (Globbing is fine here: this is a check, not a build.)
set(layers
  "clock logging protocol storage metrics cli auth http" # foundations: no other server/ folder
  "study"                                    # the study format; phase kinds as an interface
  "participants training export withdrawal"  # recruitment links; agents and blocks; CSV files; erasure
  "flow"                                     # the participant flow at run time
  "session language practice"                # live sessions; the dogs' language; Raza's practice games
  "phases"                                   # one file per phase kind, and their catalog
  "api researcher"                           # the participant API; the researcher area
  "net"                                      # listener, HTTP and WebSocket connections
  "simulate monitoring"                      # clicker simulate (in process and --connect); GET /metrics
  "app")                                     # the commands; wires everything together

set(bad "")

# learner/
file(GLOB_RECURSE learner_files "${SOURCE_DIR}/learner/*.hpp" "${SOURCE_DIR}/learner/*.cpp")
set(forbidden "boost/asio" "boost/beast" "sqlite3" "SQLiteCpp" "spdlog" "server/")
foreach(f ${learner_files})
  file(STRINGS "${f}" includes REGEX "^[ \t]*#[ \t]*include")
  foreach(line ${includes})
    foreach(word ${forbidden})
      string(FIND "${line}" "${word}" pos)
      if(NOT pos EQUAL -1)
        list(APPEND bad "${f}: ${line} (learner/ must stay pure)")
      endif()
    endforeach()
  endforeach()
endforeach()

# server/
set(level 0)
foreach(row ${layers})
  string(REPLACE " " ";" folders "${row}")
  foreach(folder ${folders})
    set(layer_of_${folder} ${level})
  endforeach()
  math(EXPR level "${level} + 1")
endforeach()
file(GLOB server_dirs LIST_DIRECTORIES true "${SOURCE_DIR}/server/*")
set(server_files "")
foreach(dir ${server_dirs})
  if(IS_DIRECTORY "${dir}")
    get_filename_component(folder "${dir}" NAME)
    if(NOT DEFINED layer_of_${folder})
      list(APPEND bad "server/${folder}/ has no layer in cmake/CheckLayers.cmake")
      continue()
    endif()
    file(GLOB_RECURSE files "${dir}/*.hpp" "${dir}/*.cpp")
    foreach(f ${files})
      list(APPEND server_files "${f}")
      file(STRINGS "${f}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"server/")
      foreach(line ${includes})
        string(REGEX REPLACE "^.*\"server/([a-z_]+)/.*$" "\\1" target "${line}")
        if(target STREQUAL folder)
          continue()
        endif()
        if(NOT DEFINED layer_of_${target})
          list(APPEND bad "${f}: ${line} (no such server folder)")
        elseif(NOT layer_of_${target} LESS layer_of_${folder})
          list(APPEND bad "${f}: ${line} (server/${folder}/ is layer ${layer_of_${folder}}, server/${target}/ is layer ${layer_of_${target}})")
        endif()
      endforeach()
    endforeach()
  endif()
endforeach()

if(bad)
  list(JOIN bad "\n" msg)
  message(FATAL_ERROR "layering rule broken:\n${msg}")
endif()
list(LENGTH learner_files n_learner)
list(LENGTH server_files n_server)
message(STATUS "layers: ${n_learner} learner files pure, ${n_server} server files within their layers")
