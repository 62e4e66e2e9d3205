# mrmha_add_library(NAME <name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
#
# One library target per layer and per representation: mrmha_<name>, alias
# mrmha::<name>, exported as mrmha::<name>, headers in <dir>/include (installed
# into include/). A target sees only the headers of the targets it links, so an
# include that skips or inverts a layer fails to compile.
function(mrmha_add_library)
  cmake_parse_arguments(A "" "NAME" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(t mrmha_${A_NAME})
  add_library(${t} ${A_SOURCES})
  add_library(mrmha::${A_NAME} ALIAS ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${A_NAME} OUTPUT_NAME ${t})
  target_include_directories(${t} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${t} PUBLIC cxx_std_20)
  target_link_libraries(${t} PUBLIC ${A_PUBLIC_DEPS} PRIVATE ${A_PRIVATE_DEPS} mrmha_warnings)
  set_property(GLOBAL APPEND PROPERTY MRMHA_INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include)
  set_property(GLOBAL APPEND PROPERTY MRMHA_LIBRARIES ${t})
endfunction()
