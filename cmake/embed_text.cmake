# Writes the bytes of the file IN as a C++ array NAME into the header OUT (no terminating NUL: sizeof NAME is
# the file's length). Run at build time by apps/CMakeLists.txt (the 3D viewer's script, apps/viewer/viewer.js):
#   cmake -DIN=FILE -DOUT=HEADER -DNAME=kName -P embed_text.cmake
file(READ "${IN}" hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," bytes "${hex}")
string(REGEX REPLACE "(('[^']+',){16})" "\\1\n  " bytes "${bytes}")
file(WRITE "${OUT}.tmp" "#pragma once\n// Generated from ${IN} by cmake/embed_text.cmake: do not edit.\n"
     "namespace mrmha::cli {\ninline constexpr char ${NAME}[] = {\n  ${bytes}\n};\n}  // namespace mrmha::cli\n")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.tmp")
