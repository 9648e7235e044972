// A DDS domain held for one test through the launcher's lock files
// (launcher/run_setup.h), so tests that ctest runs at once, and the launches they start,
// never share a domain: a run whose domain another test floods or stops is another test.
#pragma once

#include "launcher/run_setup.h"

namespace skyroute::test {

class HeldDomain {
 public:
  // The first free domain of first..first+count-1 (the range a test's security
  // deployment grants, where it has one).
  HeldDomain(int first, int count) : id_(reserveDomain(lock_, first, count)) {}
  int id() const { return id_; }

 private:
  DomainLock lock_;  // before id_: initialised first
  int id_;
};

}  // namespace skyroute::test
