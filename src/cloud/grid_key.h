#pragma once
// Integer grid cells packed into one 64-bit key, and an open-addressing table
// from key to a dense slot number, shared by the voxel and radius filters.

#include <Eigen/Core>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

namespace swoop::detail {

constexpr int kBitsPerAxis = 21;
constexpr std::int64_t kCellsPerAxis = std::int64_t{1} << kBitsPerAxis;

// Cell of `p` in a grid of `cell_size_m` whose origin is `origin`; the caller
// guarantees p >= origin and that the extent fits in kCellsPerAxis cells.
inline Eigen::Vector3i grid_cell(const Eigen::Vector3d& p, const Eigen::Vector3d& origin, double cell_size_m) {
  const Eigen::Vector3d ref = (p - origin) / cell_size_m;
  return {static_cast<int>(std::floor(ref.x())), static_cast<int>(std::floor(ref.y())),
          static_cast<int>(std::floor(ref.z()))};
}

inline std::uint64_t pack(const Eigen::Vector3i& cell) {
  return static_cast<std::uint64_t>(cell.x()) << (2 * kBitsPerAxis) |
         static_cast<std::uint64_t>(cell.y()) << kBitsPerAxis | static_cast<std::uint64_t>(cell.z());
}

class KeySlotTable {
 public:
  static constexpr std::uint32_t kNone = ~std::uint32_t{0};

  explicit KeySlotTable(std::size_t expected) {
    const std::size_t capacity = std::bit_ceil(std::max<std::size_t>(16, expected * 2));
    keys_.assign(capacity, kEmpty);
    slots_.assign(capacity, kNone);
    mask_ = capacity - 1;
  }

  // The slot of `key`; when the key is new it gets `next_slot` and `inserted` is set.
  std::uint32_t find_or_insert(std::uint64_t key, std::uint32_t next_slot, bool& inserted) {
    const std::size_t h = probe(key);
    inserted = keys_[h] == kEmpty;
    if (inserted) {
      keys_[h] = key;
      slots_[h] = next_slot;
    }
    return slots_[h];
  }

  std::uint32_t find(std::uint64_t key) const { return slots_[probe(key)]; }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

  std::size_t probe(std::uint64_t key) const {
    std::size_t h = (key * 0x9E3779B97F4A7C15ull) >> 20 & mask_;
    while (keys_[h] != kEmpty && keys_[h] != key) h = (h + 1) & mask_;
    return h;
  }

  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> slots_;
  std::size_t mask_ = 0;
};

// Throws swoop::Error(invalid_argument) when the cloud spans more cells than a key holds.
void require_grid_fits(const Eigen::Vector3d& extent_m, double cell_size_m, const char* what);

}  // namespace swoop::detail
