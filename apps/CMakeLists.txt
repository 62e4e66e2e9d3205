# The mrmha command-line tool, over the CLI support library (support/: also linked by bench/).
add_subdirectory(support)
# nlohmann/json (Debian's nlohmann-json3-dev, header-only): `mrmha track` reads plan JSON with it
# (plan_file.cpp; third_party_notes/nlohmann_json.md). The tool's own dependency: not exported.
find_package(nlohmann_json 3.10 REQUIRED)
add_executable(mrmha_cli main.cpp grid_command.cpp multi_command.cpp plan_command.cpp plan_bipedal.cpp plan_multi.cpp
                         plan_draw.cpp scene_command.cpp plan_file.cpp track_command.cpp macro_actions.cpp
                         trajectory_output.cpp plan_track.cpp view_command.cpp viewer_html.cpp macro_command.cpp)
# The 3D viewer (docs/viewer.md): its script, apps/viewer/viewer.js, embedded at build time; three.js itself is
# read at run time from Debian's libjs-three (third_party_notes/libjs_three.md), never copied into the repository.
set(MRMHA_THREE_JS_DIR "/usr/share/javascript/three" CACHE PATH "Where libjs-three installs three.min.js")
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_js.h
                   COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.js
                           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_js.h -DNAME=kViewerJs
                           -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.js ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
                   COMMENT "Embedding apps/viewer/viewer.js")
target_sources(mrmha_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_js.h)
target_include_directories(mrmha_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set_source_files_properties(viewer_html.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON
                            COMPILE_DEFINITIONS "MRMHA_THREE_JS_DIR=\"${MRMHA_THREE_JS_DIR}\"")
set_target_properties(mrmha_cli PROPERTIES OUTPUT_NAME mrmha)
target_link_libraries(mrmha_cli PRIVATE mrmha_cli_support mrmha::mrmha mrmha_warnings nlohmann_json::nlohmann_json)
