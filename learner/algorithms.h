// The registry of algorithms, by the name given in --algo: what figures and tables call
// each one, its colour, and how to build it. Every list of algorithms in the project is
// read from here; adding a learner means adding one row.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "learner/learner.h"

namespace skyroute {

// What building a learner may read.
struct LearnerSetup {
  const Scenario& scenario;
  const GridWorld& world;
  std::uint64_t seed;
  int envs;
};
using LearnerFactory = std::unique_ptr<Learner> (*)(const LearnerSetup&);

struct Algorithm {
  const char* name;          // in --algo, result files and messages
  const char* display_name;  // in figures and tables
  int colour;                // slot of the line palette; -1 for black (the exact optimum)
  LearnerFactory make;       // nullptr for the exact planner
  // What a run holds beyond its Q-table (a learned model); nullptr for none.
  std::uint64_t (*model_bytes)(std::uint64_t states, int actions) = nullptr;
};

// Every algorithm, learners first, the exact planner ("optimal") last.
const std::vector<Algorithm>& algorithms();
// nullptr for an unknown name.
const Algorithm* findAlgorithm(const std::string& name);

std::vector<std::string> algorithmNames();  // all, as --algo accepts them
std::vector<std::string> learnerNames();    // those makeLearner builds
// Throws UsageError for a name given twice, or naming the first unknown one and listing
// the known.
void checkAlgorithmNames(const std::vector<std::string>& names);
// The name a figure or table shows ("qlearning" -> "Q-learning"); an unknown name as is.
std::string displayName(const std::string& name);
// The palette slot of an algorithm; -1 (black) for the optimum and unknown names.
int colourOf(const std::string& name);

// Throws UsageError for a name that is not a learner.
std::unique_ptr<Learner> makeLearner(const std::string& name, const Scenario& scenario,
                                     const GridWorld& world, std::uint64_t seed, int envs = 1);

}  // namespace skyroute
