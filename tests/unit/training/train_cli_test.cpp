// train's architecture options (lagat::add_architecture_options): they fill
// ModelConfig, keep the paper's widths by default and refuse non-positive widths.
#include "lagat/training/train_cli.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace lagat {
namespace {

// Parses `args` (after the program name) into a ModelConfig; false when CLI11 refuses.
bool parse(std::vector<std::string> args, ModelConfig& c) {
  CLI::App app{"test"};
  add_architecture_options(app, c);
  std::vector<const char*> argv{"train"};
  for (const auto& a : args) argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), const_cast<char**>(argv.data()));
  } catch (const CLI::ParseError&) {
    return false;
  }
  return true;
}

TEST(ArchitectureOptions, DefaultToThePapersWidths) {
  ModelConfig c;
  ASSERT_TRUE(parse({}, c));
  EXPECT_EQ(c, ModelConfig{});
}

TEST(ArchitectureOptions, SetEveryWidth) {
  ModelConfig c;
  ASSERT_TRUE(parse(
      {"--conv-channels", "8,16,32", "--pool-after", "1", "--node-features", "64", "--edge-hidden",
       "24", "--edge-features", "16", "--gat-layers", "2", "--decoder-hidden", "48,32"},
      c));
  EXPECT_EQ(c.conv_channels, (std::vector<int>{8, 16, 32}));
  EXPECT_EQ(c.pool_after, 1);
  EXPECT_EQ(c.node_features, 64);
  EXPECT_EQ(c.edge_hidden, 24);
  EXPECT_EQ(c.edge_features, 16);
  EXPECT_EQ(c.gat_layers, 2);
  EXPECT_EQ(c.decoder_hidden, (std::vector<int>{48, 32}));
  EXPECT_NO_THROW(c.validate(ObsSpec{}));
}

TEST(ArchitectureOptions, RefuseNonPositiveWidths) {
  ModelConfig c;
  EXPECT_FALSE(parse({"--conv-channels", "8,0"}, c));
  EXPECT_FALSE(parse({"--node-features", "0"}, c));
  EXPECT_FALSE(parse({"--gat-layers", "-1"}, c));
}

}  // namespace
}  // namespace lagat
