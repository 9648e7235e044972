// Every algorithm skyroute knows, by the name given in --algo: what figures and tables
// call it, its colour, and what kind of thing runs it. Every list of algorithms in the
// project is read from here, in every build: a run recorded with a deep learner is named
// and coloured the same by a build that cannot train one. What builds each kind is not
// here: the learners are made by learner/algorithms.h (the deep ones by the module it
// opens on demand), the optimum by planner/exact_optimum.h. Adding an algorithm means a
// row here and its factory there.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace skyroute {

enum class AlgorithmKind {
  kTabular,  // a Q-table (or a learned model with one) in skyroute_learner
  kDeep,     // a network, in the deep learners' module (learner/deep_module.h)
  kPlanner,  // the exact optimum
};

struct AlgorithmRow {
  const char* name;          // in --algo, result files and messages
  const char* display_name;  // in figures and tables
  int colour;                // slot of the line palette; -1 for black (the exact optimum)
  AlgorithmKind kind;
};

// Every algorithm, learners first, the exact planner ("optimal") last.
const std::vector<AlgorithmRow>& algorithmTable();
// nullptr for an unknown name.
const AlgorithmRow* findAlgorithm(const std::string& name);

std::vector<std::string> algorithmNames();  // all, as --algo accepts them
std::vector<std::string> learnerNames();    // all but the planner
// Throws UsageError for a name given twice, or naming the first unknown one and listing
// the known; `known_elsewhere` may accept a name the table has not (a learner defined at
// run time, learner/algorithms.h).
void checkAlgorithmNames(const std::vector<std::string>& names,
                         const std::function<bool(const std::string&)>& known_elsewhere = nullptr);
// A name that can key results and files: a-z, 0-9 and _, from a letter.
bool isResultKey(const std::string& name);
// The name a figure or table shows ("qlearning" -> "Q-learning"); an unknown name as is.
std::string displayName(const std::string& name);
// The palette slot of an algorithm; -1 (black) for the optimum; kOtherLearnerColour
// (grey, a slot no row takes) for a name not in the table: a learner of the user's own.
constexpr int kOtherLearnerColour = 7;
int colourOf(const std::string& name);

}  // namespace skyroute
