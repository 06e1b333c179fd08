// Command-line parsing shared by the three nodes.
#include <gtest/gtest.h>

#include "cli/node_main.hpp"

using namespace aero::cli;

namespace {
NodeArgs parse(std::vector<const char*> argv, const std::vector<FlagSpec>& extra = {{"modal", true, ""}}) {
  argv.insert(argv.begin(), "node");
  return parse_node_args("node", static_cast<int>(argv.size()), argv.data(), extra);
}
std::string usage_error(std::vector<const char*> argv) {
  try {
    parse(std::move(argv));
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(NodeArgs, CommonAndNodeFlags) {
  const auto a = parse({"--config", "c.toml", "--set", "case.mach=0.5", "--set=coupler.steps=3", "--domain", "7",
                        "--modal", "6"});
  EXPECT_EQ(a.config_path, "c.toml");
  ASSERT_EQ(a.overrides.size(), 2u);
  EXPECT_EQ(a.overrides[1], "coupler.steps=3");
  EXPECT_EQ(*a.domain, 7);
  EXPECT_EQ(a.integer("modal"), 6);
}

TEST(NodeArgs, Errors) {
  EXPECT_EQ(usage_error({"--confg", "x"}), "unknown flag --confg (did you mean --config?)");
  EXPECT_EQ(usage_error({"--domain"}), "--domain needs a value");
  EXPECT_EQ(usage_error({"--domain", "x"}), "--domain x: not an integer");
  EXPECT_EQ(usage_error({"--domain", "999"}), "--domain must lie in [0, 230]");
  EXPECT_EQ(usage_error({"stray"}), "unexpected argument 'stray' (flags start with --)");
}

TEST(NodeArgs, NumberLists) {
  const auto a = parse({"--static", "100,2.5e3"}, {{"static", true, ""}});
  EXPECT_EQ(a.doubles("static"), (std::vector<double>{100.0, 2500.0}));
  const auto b = parse({"--static", "100,abc"}, {{"static", true, ""}});
  EXPECT_THROW((void)b.doubles("static"), UsageError);
}
