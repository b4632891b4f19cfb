# One library per part; each part's CMakeLists.txt names its files and the
# parts it links (docs/architecture.md draws the graph). Listed in dependency
# order: a part uses only parts above it.
# hbird_install_part(NAME [DIRECTORY dir] HEADERS h...): target hbird_NAME
# is exported as hbird::NAME in its own file hbird_NAMETargets.cmake (one
# package component per part, cmake/hbirdConfig.cmake.in), its headers (named,
# no globs) to include/hbird/<dir> (default NAME). Every installed header must
# compile on its own against the prefix (tests/install/headers_test.sh).
function(hbird_install_part name)
  cmake_parse_arguments(ARG "" "DIRECTORY" "HEADERS" ${ARGN})
  if(NOT ARG_DIRECTORY)
    set(ARG_DIRECTORY ${name})
  endif()
  set(target hbird_${name})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  add_library(hbird::${name} ALIAS ${target})
  install(TARGETS ${target} EXPORT hbird_${name}Targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT hbird_${name}Targets NAMESPACE hbird::
          DESTINATION ${HBIRD_INSTALL_CMAKEDIR})
  install(FILES ${ARG_HEADERS}
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hbird/${ARG_DIRECTORY})
  set_property(GLOBAL APPEND PROPERTY HBIRD_PARTS ${name})
  set_property(GLOBAL PROPERTY HBIRD_PART_DIRECTORY_${name} ${ARG_DIRECTORY})
endfunction()

add_subdirectory(base)
add_subdirectory(ilc)
add_subdirectory(laws)
add_subdirectory(reference)
add_subdirectory(scenario)
add_subdirectory(plant)
add_subdirectory(disturbances)
add_subdirectory(trial)
add_subdirectory(rig)
add_subdirectory(output)
add_subdirectory(plots)
add_subdirectory(report)
add_subdirectory(matfile)
add_subdirectory(sweep)
add_subdirectory(fit)
add_subdirectory(render)
add_subdirectory(cli)
