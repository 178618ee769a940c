#include "lagat/search/explored_table.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace lagat {
namespace {

TEST(ExploredTable, FindsWhatWasAddedAndKeysStayPut) {
  ExploredTable table;
  std::mt19937_64 rng(3);
  std::vector<Config> configs;
  std::vector<const Config*> keys;
  auto fake_node = [](size_t k) { return reinterpret_cast<HNode*>(k + 1); };
  for (size_t k = 0; k < 20000; ++k) {  // many rehashes of every shard
    Config q(16);
    for (auto& v : q) v = static_cast<VertexId>(rng() % 50);
    if (table.find(q) != nullptr) continue;
    configs.push_back(q);
    ExploredTable::Entry& e = table.add(Config(q));
    e.second = fake_node(configs.size() - 1);
    keys.push_back(&e.first);
  }
  ASSERT_EQ(table.size(), configs.size());
  for (size_t k = 0; k < configs.size(); ++k) {
    EXPECT_EQ(table.find(configs[k]), fake_node(k));
    EXPECT_EQ(*keys[k], configs[k]);  // the address handed out still holds the key
  }
  Config absent(16, 99);
  EXPECT_EQ(table.find(absent), nullptr);
  EXPECT_EQ(table.find(Config{}), nullptr);
}

}  // namespace
}  // namespace lagat
