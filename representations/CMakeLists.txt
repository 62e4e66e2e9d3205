# mrmha::representations: concrete state spaces. Depends on engine and heuristics.
add_library(mrmha_representations INTERFACE)
add_library(mrmha::representations ALIAS mrmha_representations)
set_target_properties(mrmha_representations PROPERTIES EXPORT_NAME representations)
target_link_libraries(mrmha_representations INTERFACE mrmha::engine mrmha::heuristics)
