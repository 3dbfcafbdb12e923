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

// Cell of a point in a grid of `cell_size_m` whose origin is `origin`; the
// caller guarantees p >= origin and that the extent fits in kCellsPerAxis cells.
// Exactly Open3D's floor((p - origin) / cell_size_m): the quotient is never
// negative, so truncation is the floor, without a libm call. (A multiplication
// by the reciprocal measured no faster here and can differ next to integers.)
class GridCells {
 public:
  GridCells(const Eigen::Vector3d& origin, double cell_size_m) : origin_(origin), cell_size_m_(cell_size_m) {}

  Eigen::Vector3i operator()(const Eigen::Vector3d& p) const {
    return {axis(p.x() - origin_.x()), axis(p.y() - origin_.y()), axis(p.z() - origin_.z())};
  }

 private:
  int axis(double offset) const { return static_cast<int>(offset / cell_size_m_); }

  Eigen::Vector3d origin_;
  double cell_size_m_;
};

inline std::uint64_t pack(const Eigen::Vector3i& cell) {
  return static_cast<std::uint64_t>(cell.x()) << (2 * kBitsPerAxis) |
         static_cast<std::uint64_t>(cell.y()) << kBitsPerAxis | static_cast<std::uint64_t>(cell.z());
}

inline Eigen::Vector3i unpack(std::uint64_t key) {
  constexpr std::uint64_t kAxis = kCellsPerAxis - 1;
  return {static_cast<int>(key >> (2 * kBitsPerAxis)), static_cast<int>((key >> kBitsPerAxis) & kAxis),
          static_cast<int>(key & kAxis)};
}

class KeySlotTable {
 public:
  static constexpr std::uint32_t kNone = ~std::uint32_t{0};

  KeySlotTable() { resize(1024); }

  // The slot of `key`; when the key is new it gets `next_slot` and `inserted` is set.
  std::uint32_t find_or_insert(std::uint64_t key, std::uint32_t next_slot, bool& inserted) {
    std::size_t h = probe(key);
    inserted = keys_[h] == kEmpty;
    if (!inserted) return slots_[h];
    if (2 * (size_ + 1) > keys_.size()) {  // stay at most half full, so probes stay short
      resize(2 * keys_.size());
      h = probe(key);
    }
    keys_[h] = key;
    slots_[h] = next_slot;
    ++size_;
    return next_slot;
  }

  std::uint32_t find(std::uint64_t key) const { return slots_[probe(key)]; }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

  std::size_t probe(std::uint64_t key) const {
    // Fibonacci hashing: the product's top bits depend on every bit of the key.
    std::size_t h = (key * 0x9E3779B97F4A7C15ull) >> shift_;
    while (keys_[h] != kEmpty && keys_[h] != key) h = (h + 1) & mask_;
    return h;
  }

  // Starts small and doubles, so a scene's table stays as small as its occupied cells.
  void resize(std::size_t capacity) {
    std::vector<std::uint64_t> keys(capacity, kEmpty);
    std::vector<std::uint32_t> slots(capacity, kNone);
    keys.swap(keys_);
    slots.swap(slots_);
    mask_ = capacity - 1;
    shift_ = 64 - std::countr_zero(capacity);
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (keys[i] != kEmpty) {
        const std::size_t h = probe(keys[i]);
        keys_[h] = keys[i];
        slots_[h] = slots[i];
      }
    }
  }

  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> slots_;
  std::size_t mask_ = 0;
  int shift_ = 64;
  std::size_t size_ = 0;
};

// Slots for the occupied cells of a grid with `dims` cells per axis: a plain
// array when the grid is small next to the point count (object clouds), a hash
// table otherwise (whole scenes). Cells outside the grid are never occupied.
class CellIndex {
 public:
  static constexpr std::uint32_t kNone = KeySlotTable::kNone;

  CellIndex(const Eigen::Vector3i& dims, std::size_t max_cells) : dims_(dims) {
    if (uses_dense(dims, max_cells)) dense_.assign(static_cast<std::size_t>(dims.cast<std::int64_t>().prod()), kNone);
  }

  std::uint32_t find_or_insert(const Eigen::Vector3i& cell, std::uint32_t next_slot, bool& inserted) {
    return find_or_insert(pack(cell), next_slot, inserted);
  }
  std::uint32_t find_or_insert(std::uint64_t key, std::uint32_t next_slot, bool& inserted) {
    if (dense_.empty()) return table_.find_or_insert(key, next_slot, inserted);
    std::uint32_t& slot = dense_[linear(unpack(key))];
    inserted = slot == kNone;
    if (inserted) slot = next_slot;
    return slot;
  }

  std::uint32_t find(const Eigen::Vector3i& cell) const {
    if (dense_.empty()) return table_.find(pack(cell));
    if ((cell.array() < 0).any() || (cell.array() >= dims_.array()).any()) return kNone;
    return dense_[linear(cell)];
  }

 private:
  static bool uses_dense(const Eigen::Vector3i& dims, std::size_t max_cells) {
    const std::int64_t cells = dims.cast<std::int64_t>().prod();
    return cells <= std::max<std::int64_t>(std::int64_t{1} << 16, 8 * static_cast<std::int64_t>(max_cells));
  }
  std::size_t linear(const Eigen::Vector3i& c) const {
    return (static_cast<std::size_t>(c.x()) * dims_.y() + c.y()) * dims_.z() + c.z();
  }

  Eigen::Vector3i dims_;
  std::vector<std::uint32_t> dense_;
  KeySlotTable table_;
};

// Cells per axis that hold every point of a cloud with this extent.
inline Eigen::Vector3i grid_dims(const Eigen::Vector3d& extent_m, double cell_size_m) {
  const Eigen::Vector3d n = (extent_m / cell_size_m).array().floor() + 2.0;
  return n.cast<int>();
}

// Throws swoop::Error(invalid_argument) when the cloud spans more cells than a key holds.
void require_grid_fits(const Eigen::Vector3d& extent_m, double cell_size_m, const char* what);

}  // namespace swoop::detail
