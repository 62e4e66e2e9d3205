#pragma once
// Content digests of the input files the commands record: `mrmha plan --json`
// writes "scene_digest", the digest of the scene file's bytes, and
// `mrmha track` refuses a plan whose digest is not the digest of the scene it
// is given (docs/plan.md, "mrmha track"). The digest is 64-bit FNV-1a
// (Fowler-Noll-Vo, offset basis 0xcbf29ce484222325, prime 0x100000001b3) over
// the bytes as stored, written as 16 lowercase hex digits. It identifies a
// file's content against accidents (another scene, an edited scene), not
// against someone forging a collision. Pure functions, thread-safe.

#include <cstdint>
#include <string>
#include <string_view>

namespace mrmha::cli {

inline constexpr std::uint64_t kFnv1a64Offset = 0xcbf29ce484222325ULL;
inline constexpr std::uint64_t kFnv1a64Prime = 0x100000001b3ULL;

/// FNV-1a of `bytes`, continuing from `h` (chunks: feed each one the previous result).
[[nodiscard]] constexpr std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = kFnv1a64Offset) noexcept {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= kFnv1a64Prime;
  }
  return h;
}
static_assert(fnv1a64("") == 0xcbf29ce484222325ULL && fnv1a64("a") == 0xaf63dc4c8601ec8cULL &&
                  fnv1a64("foobar") == 0x85944171f73967e8ULL,
              "FNV-1a 64 test vectors");

/// `h` as 16 lowercase hex digits.
[[nodiscard]] std::string digest_hex(std::uint64_t h);

/// digest_hex(fnv1a64(the file's bytes)); throws std::runtime_error ("PATH: cannot read ...") when it cannot read it.
[[nodiscard]] std::string file_digest(const std::string& path);

}  // namespace mrmha::cli
