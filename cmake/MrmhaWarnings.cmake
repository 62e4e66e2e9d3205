# mrmha_warnings: an INTERFACE target carrying the project's warning flags.
# Every target of the project links it PRIVATE; MRMHA_WERROR adds -Werror.
add_library(mrmha_warnings INTERFACE)
target_compile_options(mrmha_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference
    -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough>)
# GCC 12 reports -Wrestrict false positives inside libstdc++ for ordinary
# std::string concatenation at -O2 (GCC bug 105651); keep the rest of -Wall.
target_compile_options(mrmha_warnings INTERFACE
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
if(MRMHA_WERROR)
  target_compile_options(mrmha_warnings INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang>:-Werror>)
endif()
