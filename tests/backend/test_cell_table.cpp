// CellTable against std::unordered_map under random inserts, lookups and erasures, with keys
// chosen to collide in the table.
#include "lidar_slam/backend/cell_table.h"

#include <gtest/gtest.h>

#include <random>
#include <unordered_map>

namespace lidar_slam {
namespace {

TEST(CellTable, BehavesLikeAnUnorderedMap) {
  CellTable<int> table;
  std::unordered_map<std::uint64_t, int> reference;
  std::mt19937_64 rng(7);
  // Few distinct keys, so the same ones are inserted, erased and inserted again, and long
  // probe runs form and are broken by erasures.
  std::uniform_int_distribution<std::uint64_t> key(0, 300);
  for (int step = 0; step < 200000; ++step) {
    const std::uint64_t k = key(rng) << 40;  // high bits: the multiplicative hash must spread
    switch (rng() % 3) {
      case 0:
        table[k] = step;
        reference[k] = step;
        break;
      case 1:
        table.erase(k);
        reference.erase(k);
        break;
      default: {
        const int* found = table.find(k);
        const auto it = reference.find(k);
        ASSERT_EQ(found != nullptr, it != reference.end()) << "step " << step;
        if (found != nullptr) {
          ASSERT_EQ(*found, it->second) << "step " << step;
        }
      }
    }
    ASSERT_EQ(table.size(), reference.size()) << "step " << step;
  }
  for (const auto& [k, v] : reference) {
    ASSERT_NE(table.find(k), nullptr);
    EXPECT_EQ(*table.find(k), v);
  }
}

TEST(CellTable, MissingKeysAndEmptyTable) {
  CellTable<int> table;
  EXPECT_EQ(table.find(5), nullptr);
  table.erase(5);  // erasing from an empty table is a no-op
  EXPECT_EQ(table.size(), 0U);
  table[5] = 1;
  EXPECT_EQ(table.find(6), nullptr);
  EXPECT_EQ(table[6], 0);  // operator[] default-constructs
  EXPECT_EQ(table.size(), 2U);
}

}  // namespace
}  // namespace lidar_slam
