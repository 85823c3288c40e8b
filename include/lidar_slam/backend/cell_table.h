#pragma once
// A hash map from 63-bit cell keys to values, open addressing with linear probing and
// backward-shift deletion, for VoxelNeighbours' cells. std::unordered_map spent most of a
// k-NN query's lookups in its prime-modulo bucket step and node chase; a flat power-of-two
// table with a multiplicative hash does the same lookup in a few instructions
// (bench_local_map). Each key sits next to its value, so a lookup that finds its key has the
// value in the same cache line: a k-NN query looks up about five cells, most of them cold.
// Iteration is not offered, so nothing can depend on its order.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace lidar_slam {

template <class V>
class CellTable {
 public:
  /// Keys must be below 2^63 (VoxelNeighbours packs 3 x 21 bits): all-ones marks a free slot.
  static constexpr std::uint64_t kFree = ~std::uint64_t{0};

  const V* find(std::uint64_t key) const {
    if (size_ == 0) return nullptr;
    for (std::size_t i = home(key);; i = (i + 1) & mask_) {
      if (slots_[i].key == key) return &slots_[i].value;
      if (slots_[i].key == kFree) return nullptr;
    }
  }
  V* find(std::uint64_t key) {
    return const_cast<V*>(static_cast<const CellTable&>(*this).find(key));
  }

  /// The value of `key`, default-constructed if it was absent.
  V& operator[](std::uint64_t key) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    std::size_t i = home(key);
    for (; slots_[i].key != kFree; i = (i + 1) & mask_) {
      if (slots_[i].key == key) return slots_[i].value;
    }
    slots_[i].key = key;
    ++size_;
    return slots_[i].value;
  }

  void erase(std::uint64_t key) {
    if (size_ == 0) return;
    std::size_t i = home(key);
    for (; slots_[i].key != key; i = (i + 1) & mask_) {
      if (slots_[i].key == kFree) return;
    }
    // Backward shift: pull later entries of the probe run into the hole unless they already
    // sit between their home slot and the hole.
    for (std::size_t j = (i + 1) & mask_; slots_[j].key != kFree; j = (j + 1) & mask_) {
      const std::size_t h = home(slots_[j].key);
      const bool stays = i <= j ? (i < h && h <= j) : (i < h || h <= j);
      if (stays) continue;
      slots_[i].key = slots_[j].key;
      slots_[i].value = std::move(slots_[j].value);
      i = j;
    }
    slots_[i].key = kFree;
    slots_[i].value = V{};
    --size_;
  }

  std::size_t size() const { return size_; }

 private:
  std::size_t home(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> shift_);
  }

  void grow() {
    std::vector<Slot> old = std::move(slots_);
    const std::size_t capacity = old.empty() ? 64 : 2 * old.size();
    slots_.clear();
    slots_.resize(capacity);
    mask_ = capacity - 1;
    shift_ = 64;
    for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
    size_ = 0;
    for (Slot& slot : old) {
      if (slot.key != kFree) (*this)[slot.key] = std::move(slot.value);
    }
  }

  struct Slot {
    std::uint64_t key = kFree;
    V value{};
  };
  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  int shift_ = 64;
  std::size_t size_ = 0;
};

}  // namespace lidar_slam
