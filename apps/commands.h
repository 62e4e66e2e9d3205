#pragma once
// The subcommands of the mrmha tool. Each returns the process exit code and
// throws UsageError (exit 2) or other exceptions (exit 1, message printed).

namespace mrmha::cli {

int grid_command(int argc, char** argv);
int macro_command(int argc, char** argv);
int multi_command(int argc, char** argv);
int plan_command(int argc, char** argv);
int scene_command(int argc, char** argv);
int track_command(int argc, char** argv);
int view_command(int argc, char** argv);

}  // namespace mrmha::cli
