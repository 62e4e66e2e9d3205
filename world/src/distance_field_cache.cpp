#include "mrmha/world/distance_field_cache.h"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>
#include <vector>

namespace mrmha::world {

namespace field_cache {

constexpr char kMagic[8] = {'M', 'R', 'M', 'H', 'A', 'D', 'F', '\0'};
constexpr std::uint32_t kVersion = 1;
constexpr std::uint64_t kFnvOffset = 14695981039346656037ULL;
constexpr std::uint64_t kFnvPrime = 1099511628211ULL;

static_assert(sizeof(DistanceField::Cell) == 16, "cells are stored as 16 raw bytes");

std::uint64_t fnv(const void* data, std::size_t n, std::uint64_t h = kFnvOffset) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= kFnvPrime;
  }
  return h;
}

/// Appends plain values to a byte string.
struct Writer {
  std::string bytes;
  template <class T>
  void put(const T& v) {
    bytes.append(reinterpret_cast<const char*>(&v), sizeof(T));  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast)
  }
  void put_raw(const void* p, std::size_t n) { bytes.append(static_cast<const char*>(p), n); }
};

/// Reads plain values from a byte string; throws when it runs out.
struct Reader {
  const std::string& bytes;
  std::size_t at = 0;
  void need(std::size_t n) const {
    if (bytes.size() - at < n) throw std::runtime_error("the file ends early");
  }
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, bytes.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
  }
  void get_raw(void* p, std::size_t n) {
    need(n);
    std::memcpy(p, bytes.data() + at, n);
    at += n;
  }
};

void put_options(Writer& w, const DistanceFieldOptions& o) {
  w.put(o.cell);
  w.put(o.near);
  w.put(o.reach);
  w.put(o.padding);
  w.put(o.margin);
  w.put(static_cast<std::uint64_t>(o.max_cells));
}

}  // namespace field_cache

std::uint64_t distance_field_key(const CollisionWorld& world, const DistanceFieldOptions& options) {
  field_cache::Writer w;
  w.put(field_cache::kVersion);
  field_cache::put_options(w, options);
  w.put(static_cast<std::uint64_t>(world.solids().size()));
  for (const Solid& s : world.solids()) {
    w.put(static_cast<std::uint32_t>(s.shape));
    for (int a = 0; a < 3; ++a) w.put(s.size[a]);
    for (int i = 0; i < 16; ++i) w.put(s.pose.matrix().data()[i]);
  }
  return field_cache::fnv(w.bytes.data(), w.bytes.size());
}

std::filesystem::path default_cache_dir() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x != nullptr && *x != '\0') {
    return std::filesystem::path(x) / "mrmha";
  }
  if (const char* h = std::getenv("HOME"); h != nullptr && *h != '\0') {
    return std::filesystem::path(h) / ".cache" / "mrmha";
  }
  return {};
}

void write_field_file(const DistanceField& field, std::uint64_t key, const std::filesystem::path& file) {
  field_cache::Writer w;
  w.put_raw(field_cache::kMagic, sizeof(field_cache::kMagic));
  w.put(field_cache::kVersion);
  w.put(std::uint32_t{0});
  w.put(key);
  field_cache::put_options(w, field.options());
  const Eigen::AlignedBox3d g = field.grid_bounds();
  for (int a = 0; a < 3; ++a) w.put(field.solid_count() == 0 ? 0.0 : g.min()[a]);
  for (int a = 0; a < 3; ++a) w.put(field.solid_count() == 0 ? 0.0 : g.max()[a]);
  for (int a = 0; a < 3; ++a) w.put(static_cast<std::int32_t>(field.dims()[a]));
  w.put(std::int32_t{0});
  w.put(static_cast<std::uint64_t>(field.field_solids().size()));
  w.put(static_cast<std::uint64_t>(field.cells().size()));
  w.put(static_cast<std::uint64_t>(field.lists().size()));
  for (const DistanceField::FieldSolid& s : field.field_solids()) {
    for (int i = 0; i < 9; ++i) w.put(s.to_local.data()[i]);
    for (int a = 0; a < 3; ++a) w.put(s.centre[a]);
    for (int a = 0; a < 3; ++a) w.put(s.half[a]);
    w.put(s.cylinder);
    w.put(std::uint32_t{0});
  }
  w.put_raw(field.cells().data(), field.cells().size() * sizeof(DistanceField::Cell));
  w.put_raw(field.lists().data(), field.lists().size() * sizeof(std::uint32_t));
  w.put(field_cache::fnv(w.bytes.data(), w.bytes.size()));

  // A temporary of our own next to the file, then one rename.
  std::random_device rd;
  const std::filesystem::path tmp =
      file.parent_path() / (file.filename().string() + ".tmp" + std::to_string(rd()) + std::to_string(rd()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out.write(w.bytes.data(), static_cast<std::streamsize>(w.bytes.size()));
    out.close();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("cannot write " + tmp.string());
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot rename the cache file to " + file.string());
  }
}

DistanceField read_field_file(const std::filesystem::path& file, std::uint64_t key,
                              const DistanceFieldOptions& options) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throw std::runtime_error("no cache file");
  if (size > (std::uintmax_t{1} << 34)) throw std::runtime_error("the file is too large");
  std::ifstream in(file, std::ios::binary);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (!in || !in.read(bytes.data(), static_cast<std::streamsize>(size)))
    throw std::runtime_error("cannot read the file");
  if (bytes.size() < sizeof(field_cache::kMagic) + 8 || std::memcmp(bytes.data(), field_cache::kMagic, 8) != 0)
    throw std::runtime_error("not a field file");
  if (bytes.size() < 8 + sizeof(std::uint64_t)) throw std::runtime_error("the file ends early");
  std::uint64_t sum = 0;
  std::memcpy(&sum, bytes.data() + bytes.size() - sizeof(sum), sizeof(sum));
  if (sum != field_cache::fnv(bytes.data(), bytes.size() - sizeof(sum))) throw std::runtime_error("checksum mismatch");
  field_cache::Reader r{bytes, 8};
  if (r.get<std::uint32_t>() != field_cache::kVersion) throw std::runtime_error("another format version");
  (void)r.get<std::uint32_t>();
  if (const auto k = r.get<std::uint64_t>(); key != 0 && k != key) throw std::runtime_error("another key");
  DistanceFieldOptions o;
  o.cell = r.get<double>();
  o.near = r.get<double>();
  o.reach = r.get<double>();
  o.padding = r.get<double>();
  o.margin = r.get<double>();
  o.max_cells = static_cast<std::size_t>(r.get<std::uint64_t>());
  if (o.cell != options.cell || o.near != options.near || o.reach != options.reach || o.padding != options.padding ||
      o.margin != options.margin || o.max_cells != options.max_cells) {
    throw std::runtime_error("other options");
  }
  Eigen::Vector3d lo;
  Eigen::Vector3d hi;
  Eigen::Vector3i dims;
  for (int a = 0; a < 3; ++a) lo[a] = r.get<double>();
  for (int a = 0; a < 3; ++a) hi[a] = r.get<double>();
  for (int a = 0; a < 3; ++a) dims[a] = r.get<std::int32_t>();
  (void)r.get<std::int32_t>();
  const auto ns = r.get<std::uint64_t>();
  const auto nc = r.get<std::uint64_t>();
  const auto nl = r.get<std::uint64_t>();
  constexpr std::size_t kSolidBytes = 15 * sizeof(double) + 2 * sizeof(std::uint32_t);
  const std::size_t left = bytes.size() - r.at - sizeof(sum);
  if (ns > left / kSolidBytes || nc > left / sizeof(DistanceField::Cell) || nl > left / sizeof(std::uint32_t) ||
      ns * kSolidBytes + nc * sizeof(DistanceField::Cell) + nl * sizeof(std::uint32_t) != left) {
    throw std::runtime_error("array sizes do not match the file size");
  }
  std::vector<DistanceField::FieldSolid> solids(ns);
  for (DistanceField::FieldSolid& s : solids) {
    for (int i = 0; i < 9; ++i) s.to_local.data()[i] = r.get<double>();
    for (int a = 0; a < 3; ++a) s.centre[a] = r.get<double>();
    for (int a = 0; a < 3; ++a) s.half[a] = r.get<double>();
    s.cylinder = r.get<std::uint32_t>();
    (void)r.get<std::uint32_t>();
  }
  std::vector<DistanceField::Cell> cells(nc);
  r.get_raw(cells.data(), nc * sizeof(DistanceField::Cell));
  std::vector<std::uint32_t> lists(nl);
  r.get_raw(lists.data(), nl * sizeof(std::uint32_t));
  try {
    return DistanceField::from_parts(o, Eigen::AlignedBox3d(lo, hi), dims, std::move(solids), std::move(cells),
                                     std::move(lists));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
}

CachedField load_or_build_field(const CollisionWorld& world, const std::filesystem::path& dir,
                                const DistanceFieldOptions& options) {
  CachedField out;
  const std::uint64_t key = distance_field_key(world, options);
  std::ostringstream name;
  name << "field-" << std::hex << key << ".bin";
  out.file = dir / name.str();
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  std::error_code ec;
  if (std::filesystem::exists(out.file, ec)) {
    try {
      out.field = read_field_file(out.file, key, options);
      out.from_cache = true;
      out.seconds = elapsed();
      return out;
    } catch (const std::exception& e) {
      out.note = std::string("cache file not used (") + e.what() + "), rebuilt";
    }
  }
  out.field = DistanceField(world, options);
  try {
    std::filesystem::create_directories(dir, ec);
    if (ec) throw std::runtime_error("cannot create " + dir.string() + ": " + ec.message());
    write_field_file(out.field, key, out.file);
    out.written = true;
  } catch (const std::exception& e) {
    out.note += (out.note.empty() ? "" : "; ") + std::string("not cached: ") + e.what();
  }
  out.seconds = elapsed();
  return out;
}

}  // namespace mrmha::world
