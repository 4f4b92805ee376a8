# Fails when a file of the SUMO-free core includes a SUMO header.
file(GLOB_RECURSE core_files ${ROOT}/controller/*.h ${ROOT}/controller/*.cc
                             ${ROOT}/dynamics/*.h ${ROOT}/dynamics/*.cc)
set(bad "")
foreach(f ${core_files})
  file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](libsumo|libtraci|utils/traci|microsim|traci-server)")
  if(lines)
    list(APPEND bad "${f}: ${lines}")
  endif()
endforeach()
if(bad)
  message(FATAL_ERROR "SUMO header included in the SUMO-free core:\n${bad}")
endif()
message(STATUS "core is SUMO-free (${CMAKE_ARGC} args, checked files)")
