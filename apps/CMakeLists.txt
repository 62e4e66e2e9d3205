# The mrmha command-line tool, over the CLI support library (support/: also linked by bench/).
add_subdirectory(support)
# nlohmann/json (Debian's nlohmann-json3-dev, header-only): `mrmha track` reads plan JSON with it
# (plan_file.cpp; third_party_notes/nlohmann_json.md). The tool's own dependency: not exported.
find_package(nlohmann_json 3.10 REQUIRED)
add_executable(mrmha_cli main.cpp grid_command.cpp multi_command.cpp plan_command.cpp plan_bipedal.cpp plan_multi.cpp
                         plan_draw.cpp scene_command.cpp plan_file.cpp track_command.cpp
                         trajectory_output.cpp plan_track.cpp)
set_target_properties(mrmha_cli PROPERTIES OUTPUT_NAME mrmha)
target_link_libraries(mrmha_cli PRIVATE mrmha_cli_support mrmha::mrmha mrmha_warnings nlohmann_json::nlohmann_json)
