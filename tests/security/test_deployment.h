// A deployment made by `security init` in a test's temporary folder.
#pragma once

#include <sstream>
#include <string>

#include "security/deployment.h"
#include "tests/apps/process_test_util.h"

namespace skyroute::test {

class DeploymentTest : public TempDirTest {
 protected:
  void makeDeployment(const DomainRange& domains = {}) {
    deployment_ = (dir_ / "deployment").string();
    SecurityInitOptions options;
    options.directory = deployment_;
    options.domains = domains;
    std::ostringstream progress;
    initSecurity(options, progress);
    progress_ = progress.str();
  }
  std::string deployment_, progress_;
};

// A deployment for every domain, made before each test.
class MadeDeploymentTest : public DeploymentTest {
 protected:
  void SetUp() override {
    DeploymentTest::SetUp();
    makeDeployment();
  }
};

}  // namespace skyroute::test
