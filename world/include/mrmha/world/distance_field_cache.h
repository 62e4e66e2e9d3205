#pragma once
// A file cache of DistanceFields (distance_field.h), one file per scene content and options.
//
// Key: a 64-bit FNV-1a hash of the cache format version, the field's options and every solid
// the field is built from (shape, sizes, pose: the scene's content after expansion, so an edit
// of the scene file, of its expansion rules or of the options gives another key). The file is
// `<dir>/field-<key in hex>.bin`.
// Robustness: a file is trusted only when its size, magic, version, key, array sizes and a
// trailing FNV-1a checksum of all its bytes match and DistanceField::from_parts() accepts its
// arrays; anything else (missing, partial, corrupt, foreign) is rebuilt and rewritten. Files are
// written to a temporary name and renamed, so readers never see half a file. A directory that
// cannot be created or written only costs the write (the built field is returned, `note` says why).
// Threads: distinct processes may race on one file; each writes its own temporary, and a rename
// replaces a whole file, so a reader sees an old or a new complete file.

#include <cstdint>
#include <filesystem>
#include <string>

#include "mrmha/world/collision_world.h"
#include "mrmha/world/distance_field.h"

namespace mrmha::world {

/// The cache key of the field of `world` with `options`.
[[nodiscard]] std::uint64_t distance_field_key(const CollisionWorld& world, const DistanceFieldOptions& options);

/// $XDG_CACHE_HOME/mrmha, else $HOME/.cache/mrmha; empty when neither variable is set.
[[nodiscard]] std::filesystem::path default_cache_dir();

struct CachedField {
  DistanceField field;
  bool from_cache = false;     // loaded (else built)
  bool written = false;        // built and stored
  std::filesystem::path file;  // the cache file
  double seconds = 0.0;        // to load or to build (and write)
  std::string note;            // why a file was not used or not written ("" when all went well)
};

/// The field of `world` from `dir` when a valid file is there, else built and written there.
[[nodiscard]] CachedField load_or_build_field(const CollisionWorld& world, const std::filesystem::path& dir,
                                              const DistanceFieldOptions& options = {});

/// Writes / reads one field file (for tests and tools). read_field_file() throws
/// std::runtime_error naming what does not match (`key` 0: any key).
void write_field_file(const DistanceField& field, std::uint64_t key, const std::filesystem::path& file);
[[nodiscard]] DistanceField read_field_file(const std::filesystem::path& file, std::uint64_t key,
                                            const DistanceFieldOptions& options);

}  // namespace mrmha::world
