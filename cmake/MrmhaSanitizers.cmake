# MRMHA_SANITIZER applies one sanitizer set to every target of the build.
if(MRMHA_SANITIZER)
  set(_allowed "address" "undefined" "address,undefined" "thread")
  if(NOT MRMHA_SANITIZER IN_LIST _allowed)
    message(FATAL_ERROR "MRMHA_SANITIZER='${MRMHA_SANITIZER}' is not one of: address, undefined, address,undefined, thread")
  endif()
  # -g1: line tables and function names, enough for the sanitizers' stack traces; full -g made the
  # sanitizer builds a third slower to compile (measured on multi_graph.cpp: 28.6 s -g, 19.2 s -g1).
  add_compile_options(-fsanitize=${MRMHA_SANITIZER} -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=${MRMHA_SANITIZER})
  # Every sanitizer build checks the graph-context downcasts (engine/graph.h, context_cast) with
  # dynamic_cast as debug builds do: scripts/test.sh leaves UBSan's vptr check out, which would catch them.
  add_compile_definitions(MRMHA_CHECKED_CASTS)
  if(MRMHA_SANITIZER MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
    # MRMHA_UBSAN_SKIP: UBSan checks left out (scripts/test.sh: null,alignment,vptr; docs/testing.md).
    if(MRMHA_UBSAN_SKIP)
      if(NOT MRMHA_UBSAN_SKIP MATCHES "^[a-z-]+(,[a-z-]+)*$")
        message(FATAL_ERROR "MRMHA_UBSAN_SKIP='${MRMHA_UBSAN_SKIP}' is not a comma-separated list of UBSan checks")
      endif()
      add_compile_options(-fno-sanitize=${MRMHA_UBSAN_SKIP})
    endif()
  endif()
endif()
