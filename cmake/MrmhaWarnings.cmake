# mrmha_warnings: an INTERFACE target carrying the project's warning flags.
# Every target of the project links it PRIVATE; MRMHA_WERROR adds -Werror.
add_library(mrmha_warnings INTERFACE)
target_compile_options(mrmha_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference
    -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough>)
if(MRMHA_WERROR)
  target_compile_options(mrmha_warnings INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang>:-Werror>)
endif()
