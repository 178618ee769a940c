// open_policy: the model named or chosen from the catalog, on the Eigen backend or
// one a library registered; clear errors for a missing model, an unknown or
// absent backend, and a device the Eigen backend cannot use.
#include "lagat/inference/open_policy.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "lagat/util/error.hpp"
#include "test_util.hpp"

namespace lagat {
namespace {

std::string shipped_model() {
  return (std::filesystem::path(__FILE__).parent_path() / "../../../models/magat-quick/model.pt")
      .string();
}

TEST(OpenPolicy, TheNamedModelOnTheEigenBackend) {
  if (!std::filesystem::exists(shipped_model())) GTEST_SKIP() << "no shipped model";
  PolicySource s;
  s.model = shipped_model();
  const OpenedPolicy p = open_policy(s, nullptr, "test");
  ASSERT_NE(p.policy, nullptr);
  EXPECT_EQ(p.policy->backend(), "eigen");
  EXPECT_EQ(p.choice.path, shipped_model());
  EXPECT_EQ(p.choice.choice(), "given");
}

TEST(OpenPolicy, WithoutAModelThePretrainedDefaultOfTheModelsFolder) {
  const std::string dir =
      (std::filesystem::path(__FILE__).parent_path() / "../../../models").string();
  if (!std::filesystem::exists(pretrained_model_path(dir))) GTEST_SKIP() << "no shipped models";
  PolicySource s;
  s.models_dir = dir;
  const OpenedPolicy p = open_policy(s, nullptr, "test");  // several maps: the default
  EXPECT_EQ(p.choice.path, pretrained_model_path(dir));
  EXPECT_EQ(p.choice.choice(), "pre-trained");
}

TEST(OpenPolicy, ClearErrors) {
  test::ScratchDir dir;
  PolicySource s;
  s.model = dir.path() + "/none/model.pt";
  try {
    open_policy(s, nullptr, "test");
    FAIL() << "a missing model loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_policy(shipped_model(), "onnx", PolicyOptions{}), Error);
  if (!std::filesystem::exists(shipped_model())) return;
  PolicyOptions cuda;
  cuda.device = "cuda";
  try {
    load_policy(shipped_model(), "eigen", cuda);
    FAIL() << "the Eigen backend took a GPU";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs the torch backend"), std::string::npos) << e.what();
  }
  if (!policy_backend_available("torch")) {
    EXPECT_THROW(load_policy(shipped_model(), "torch", PolicyOptions{}), Error);
    EXPECT_THROW(load_policy(shipped_model(), "", cuda), Error);  // a GPU means torch
  }
}

TEST(OpenPolicy, ARegisteredBackendGetsThePathAndOptions) {
  if (!std::filesystem::exists(shipped_model())) GTEST_SKIP() << "no shipped model";
  std::string seen_path;
  PolicyOptions seen;
  register_policy_backend("torch", [&](const std::string& path, const PolicyOptions& o) {
    seen_path = path;
    seen = o;
    return Policy(path, ModelExpectation{}, PolicyOptions{});  // any backend: Eigen here
  });
  EXPECT_TRUE(policy_backend_available("torch"));
  PolicyOptions o;
  o.device = "cuda:1";
  o.threads = 0;  // one per core
  o.channels_last = true;
  const auto p = load_policy(shipped_model(), "", o);  // cuda: the torch backend
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(seen_path, shipped_model());
  EXPECT_EQ(seen.device, "cuda:1");
  EXPECT_GE(seen.threads, 1);
  EXPECT_TRUE(seen.channels_last);
}

}  // namespace
}  // namespace lagat
