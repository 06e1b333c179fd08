#pragma once
// Helpers for the transport tests: a fresh domain and run id per test, so that tests under
// ctest -j (and other people's runs on this machine) never meet.
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "idl/transport/session.hpp"

namespace aero::transport::test {

/// A run id unique to this process and test.
inline std::string unique_run_id() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string("unit-") + info->name() + "-" + std::to_string(getpid());
}

/// A domain id in [100, 139] that depends on the process id (integration tests use 150..155).
inline int unique_domain() { return 100 + static_cast<int>(getpid() % 40); }

inline SessionOptions options(const std::string& node, const std::string& hash = "0123456789abcdef") {
  SessionOptions o;
  o.node = node;
  o.run_id = unique_run_id();
  o.domain = unique_domain();
  o.config_hash = hash;
  o.mode = "unit-test";
  o.lease_s = 1.0;
  return o;
}

}  // namespace aero::transport::test
