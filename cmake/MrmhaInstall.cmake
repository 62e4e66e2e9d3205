# MrmhaInstall: install rules and the exported CMake package `mrmha`.
#
# Included at the end of the top-level CMakeLists.txt, once every target exists.
# A consumer does
#
#   find_package(mrmha REQUIRED)
#   target_link_libraries(app PRIVATE mrmha::mrmha)   # or mrmha::engine, ...
#
# Layout under CMAKE_INSTALL_PREFIX (GNUInstallDirs):
#   include/mrmha/...                     headers of engine, world, robot, heuristics, representations/*
#   lib/libmrmha_*.a                      the compiled libraries (static or shared)
#   lib/cmake/mrmha/mrmhaConfig.cmake     + mrmhaConfigVersion.cmake, mrmhaTargets*.cmake
#   bin/mrmha                             the command-line tool, when it is built
#   share/mrmha/{scenes,robots,data/movingai}  the data the tool's defaults name; it finds them
#                                         at <exe>/../share/mrmha (apps/support/.../data_files.h)
#
# What gets exported: the umbrella target `mrmha` and everything of this project it
# links, transitively (see _mrmha_collect_exported below). That closure matters:
#  * mrmha_warnings is an INTERFACE target linked PRIVATE by every library. For a
#    STATIC library CMake still records PRIVATE link dependencies in the exported
#    INTERFACE_LINK_LIBRARIES as $<LINK_ONLY:mrmha::warnings>, so install(EXPORT)
#    fails with "requires target mrmha_warnings that is not in any export set"
#    unless mrmha_warnings is in the same export set. It is; its flags are made
#    BUILD_INTERFACE-only so the installed copy carries no compile options (and
#    LINK_ONLY would not propagate them anyway).
#  * Every library made by mrmha_add_library (cmake/MrmhaLibrary.cmake) is exported and
#    its include/ installed without editing this file.
# Works for STATIC, SHARED, OBJECT and INTERFACE libraries alike: install(TARGETS)
# ignores the artifact destinations that do not apply to a target's type.

include(CMakePackageConfigHelpers)

set(MRMHA_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/mrmha CACHE STRING
    "Where mrmhaConfig.cmake is installed, relative to CMAKE_INSTALL_PREFIX")
mark_as_advanced(MRMHA_INSTALL_CMAKEDIR)

# ---------------------------------------------------------------------------
# The set of targets to export: the named public libraries plus the closure of
# this project's (non-imported) targets reachable over INTERFACE_LINK_LIBRARIES.
# ---------------------------------------------------------------------------
function(_mrmha_collect_exported out_var)
  set(result "")
  set(queue ${ARGN})
  while(queue)
    list(POP_FRONT queue item)
    # $<LINK_ONLY:x> is how PRIVATE deps of static libraries are recorded.
    if(item MATCHES "^\\$<LINK_ONLY:([^$<>]+)>$")
      set(item "${CMAKE_MATCH_1}")
    elseif(item MATCHES "\\$<")
      # $<BUILD_INTERFACE:...> is not exported; other generator expressions are
      # left to install(EXPORT), which reports what it cannot resolve.
      continue()
    endif()
    if(NOT TARGET "${item}")
      continue()  # a plain library name or flag (e.g. -lm)
    endif()
    get_target_property(aliased "${item}" ALIASED_TARGET)
    if(aliased)
      set(item "${aliased}")
    endif()
    get_target_property(imported "${item}" IMPORTED)
    if(imported OR item IN_LIST result)
      continue()  # TBB::tbb, Threads::Threads, Eigen3::Eigen, fcl: found via find_dependency
    endif()
    get_target_property(type "${item}" TYPE)
    if(NOT type MATCHES "^(STATIC|SHARED|MODULE|OBJECT|INTERFACE)_LIBRARY$")
      continue()
    endif()
    list(APPEND result "${item}")
    get_target_property(deps "${item}" INTERFACE_LINK_LIBRARIES)
    if(deps)
      list(APPEND queue ${deps})
    endif()
  endwhile()
  set(${out_var} "${result}" PARENT_SCOPE)
endfunction()

set(_mrmha_roots "")
get_property(_mrmha_libraries GLOBAL PROPERTY MRMHA_LIBRARIES)
foreach(_t IN ITEMS mrmha mrmha_engine ${_mrmha_libraries} mrmha_warnings)
  if(TARGET ${_t})
    list(APPEND _mrmha_roots ${_t})
  endif()
endforeach()
if(NOT TARGET mrmha)
  message(FATAL_ERROR "MrmhaInstall: the umbrella target 'mrmha' does not exist; include this file last")
endif()
_mrmha_collect_exported(_mrmha_export_targets ${_mrmha_roots})
message(STATUS "mrmha: exporting ${_mrmha_export_targets}")

# mrmha::warnings in the installed package: no flags (they are for building mrmha itself).
if(TARGET mrmha_warnings)
  get_target_property(_mrmha_warn_opts mrmha_warnings INTERFACE_COMPILE_OPTIONS)
  if(_mrmha_warn_opts AND NOT _mrmha_warn_opts MATCHES "^\\$<BUILD_INTERFACE:")
    string(JOIN ";" _mrmha_warn_opts_joined ${_mrmha_warn_opts})
    set_property(TARGET mrmha_warnings PROPERTY INTERFACE_COMPILE_OPTIONS "$<BUILD_INTERFACE:${_mrmha_warn_opts_joined}>")
  endif()
  get_target_property(_mrmha_warn_name mrmha_warnings EXPORT_NAME)
  if(NOT _mrmha_warn_name)
    set_target_properties(mrmha_warnings PROPERTIES EXPORT_NAME warnings)
  endif()
endif()

# mrmha_warnings goes into the same export set but gets no include directory.
set(_mrmha_lib_targets ${_mrmha_export_targets})
if(TARGET mrmha_warnings AND mrmha_warnings IN_LIST _mrmha_lib_targets)
  list(REMOVE_ITEM _mrmha_lib_targets mrmha_warnings)
  install(TARGETS mrmha_warnings EXPORT mrmhaTargets)
endif()
install(TARGETS ${_mrmha_lib_targets}
  EXPORT mrmhaTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  OBJECTS DESTINATION ${CMAKE_INSTALL_LIBDIR}/mrmha-objects
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# ---------------------------------------------------------------------------
# Headers: every component's include/ tree merges into one include/.
# ---------------------------------------------------------------------------
get_property(_mrmha_include_dirs GLOBAL PROPERTY MRMHA_INCLUDE_DIRS)
list(PREPEND _mrmha_include_dirs ${PROJECT_SOURCE_DIR}/engine/include)
foreach(_d IN LISTS _mrmha_include_dirs)
  install(DIRECTORY ${_d}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
    FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp" PATTERN "*.inl" PATTERN "*.ipp")
endforeach()

# ---------------------------------------------------------------------------
# The command-line tool (apps/), when it is part of this build.
# ---------------------------------------------------------------------------
if(TARGET mrmha_cli)
  install(TARGETS mrmha_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# ---------------------------------------------------------------------------
# The data the commands' defaults name (scenes/industrial.yaml, robots/atlas_v3.yaml,
# data/movingai/...), under share/mrmha with the same relative paths: the tool looks
# for a default at <exe>/../share/mrmha/<path> after $MRMHA_DATA_DIR and the working
# directory (apps/support/include/mrmha/cli/data_files.h), so keep the layout
# bin/ + share/mrmha/ (CMAKE_INSTALL_BINDIR and CMAKE_INSTALL_DATADIR at their defaults).
# ---------------------------------------------------------------------------
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes ${PROJECT_SOURCE_DIR}/robots
        DESTINATION ${CMAKE_INSTALL_DATADIR}/mrmha)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/movingai DESTINATION ${CMAKE_INSTALL_DATADIR}/mrmha/data)

# ---------------------------------------------------------------------------
# The package files.
# ---------------------------------------------------------------------------
# Optional dependencies: a find_dependency() line for each package this build
# found and whose targets the exported libraries may reference. Extend here
# (yaml-cpp, urdfdom, ...) when a library starts to link them PUBLIC.
set(MRMHA_CONFIG_EXTRA_DEPENDENCIES "")
# Static libraries export their PRIVATE dependencies as $<LINK_ONLY:...>, so
# every package the representations link must be found by consumers too.
foreach(_dep_pair "fcl|fcl" "ccd|ccd" "yaml-cpp|yaml-cpp" "urdfdom::urdfdom_model|urdfdom"
                  "urdfdom_headers::urdfdom_headers|urdfdom_headers" "console_bridge::console_bridge|console_bridge"
                  "assimp::assimp|assimp")
  string(REPLACE "|" ";" _dep "${_dep_pair}")
  list(GET _dep 0 _dep_target)
  list(GET _dep 1 _dep_package)
  if(TARGET ${_dep_target})
    string(APPEND MRMHA_CONFIG_EXTRA_DEPENDENCIES "find_dependency(${_dep_package})\n")
  endif()
endforeach()

# NLopt (mrmha::macro, PRIVATE): its C++ build's config, which a plain find_dependency(NLopt) would miss
# for the C build's that libnlopt-dev installs beside it (third_party_notes/nlopt.md).
if(TARGET NLopt::nlopt_cxx)
  string(APPEND MRMHA_CONFIG_EXTRA_DEPENDENCIES "find_dependency(NLopt 2.7 CONFIG HINTS \"${NLopt_DIR}\")\n")
endif()

install(EXPORT mrmhaTargets
  NAMESPACE mrmha::
  FILE mrmhaTargets.cmake
  DESTINATION ${MRMHA_INSTALL_CMAKEDIR})

configure_package_config_file(
  ${PROJECT_SOURCE_DIR}/cmake/mrmhaConfig.cmake.in
  ${PROJECT_BINARY_DIR}/mrmhaConfig.cmake
  INSTALL_DESTINATION ${MRMHA_INSTALL_CMAKEDIR})
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/mrmhaConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMajorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/mrmhaConfig.cmake
  ${PROJECT_BINARY_DIR}/mrmhaConfigVersion.cmake
  DESTINATION ${MRMHA_INSTALL_CMAKEDIR})

unset(_mrmha_roots)
unset(_mrmha_export_targets)
unset(_mrmha_lib_targets)
unset(_mrmha_include_dirs)
unset(_mrmha_libraries)
