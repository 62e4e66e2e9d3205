# The mrmha command-line tool.
add_executable(mrmha_cli main.cpp cli_args.cpp grid_command.cpp multi_command.cpp plan_command.cpp plan_multi.cpp
                         scene_command.cpp)
set_target_properties(mrmha_cli PROPERTIES OUTPUT_NAME mrmha)
target_link_libraries(mrmha_cli PRIVATE mrmha::mrmha mrmha_warnings)
