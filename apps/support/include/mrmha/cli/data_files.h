#pragma once
// The data files the commands name by default (scenes/industrial.yaml,
// robots/atlas_v3.yaml, data/movingai/brc202d.map), found at run time, never
// through a path compiled in. The rule:
//
//  * a path the user gives (--scene FILE) is used as given: absolute, or
//    relative to the working directory;
//  * a default, a path relative to the data root, is looked up in
//      1. $MRMHA_DATA_DIR/<path>           (when the variable is set),
//      2. <working directory>/<path>        (the repository root, for a build tree),
//      3. <exe>/../share/mrmha/<path>       (the installed data: cmake/MrmhaInstall.cmake);
//    the first that exists wins. None: std::runtime_error listing the places.

#include <string>

#include "mrmha/cli/args.h"

namespace mrmha::cli {

/// `relative` found by the rule above; throws std::runtime_error naming where it looked.
[[nodiscard]] std::string find_data_file(const std::string& relative);

/// The file of option `name`: its value when given, else its default found by find_data_file().
[[nodiscard]] std::string data_option(const Args& args, const std::string& name);

}  // namespace mrmha::cli
