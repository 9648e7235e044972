// What a learner of a federation publishes every round, and the fleet's answer: a
// tabular learner's Q-values with its visit counts (how often it took each pair in its
// own flights), as bytes a topic carries. An update holds only the entries that changed
// since the fleet values the learner last took up (its own visits since the last round
// too), or every entry (updateOf gives the smaller of the two; a learner's and the
// fleet's first updates are whole: "compressed where it pays"). Layout, little
// endian: "SRFU", version 1, kind (0 every entry, 1 changed entries), 2 bytes zero;
// learner u32, round u32, steps u64 (its real steps so far, FedAvg's weight), pairs u32
// (the table's size), entries u32; for kind 1 the entries' indices u32 x entries, then
// values f64 x entries and visits u32 x entries. The fleet's values travel the same way
// (learner = kFleet, steps 0), with every learner's visits summed: an entry nobody took
// (0) says nothing, and a learner keeps its own value there. Kind 2 is a network's
// parameters (ModelUpdate::network): every entry, values f32 x entries (each exactly a
// float, as the parameters are), then one visits u32 for all (every parameter weighs as
// the learner's steps): 4 bytes an entry instead of 12.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace skyroute {

struct ModelUpdate {
  std::uint32_t learner = 0;
  std::uint32_t round = 0;
  std::uint64_t steps = 0;
  std::uint32_t pairs = 0;  // the whole table's entries
  // Changed entries only, at the ascending indices `index`; or every entry in order.
  bool changed_only = false;
  std::vector<std::uint32_t> index;
  std::vector<double> values;
  std::vector<std::uint32_t> visits;
  // A network's parameters (kind 2): every entry, each value a float, one visit count
  // (visits all equal).
  bool network = false;
};

inline constexpr std::uint32_t kFleet = 0xffffffffu;

// The update of `values` / `visits` against what the receiver holds already (`known_values`,
// `known_visits`; empty: nothing), in the smaller of the two kinds.
ModelUpdate updateOf(std::uint32_t learner, std::uint32_t round, std::uint64_t steps,
                     const std::vector<double>& values, const std::vector<std::uint32_t>& visits,
                     const std::vector<double>& known_values,
                     const std::vector<std::uint32_t>& known_visits);

// Throws std::logic_error for a network update that is not one (changed entries, a value
// that is not a float, visits that differ).
std::string encodeUpdate(const ModelUpdate& update);
// The encoded size of an update of every entry of a table of `pairs` entries, of a
// network's parameters with `network`.
std::size_t wholeTableBytes(std::uint32_t pairs, bool network = false);
// Throws std::invalid_argument saying what is wrong: a short or long buffer, another
// magic or version, indices out of range or not ascending, a table of another size than
// `pairs` (the receiver's), a value that is not finite.
ModelUpdate decodeUpdate(const std::string& bytes, std::uint32_t pairs);

// Writes the update's entries over `values` and `visits` (each of update.pairs entries).
void applyUpdate(const ModelUpdate& update, std::vector<double>& values,
                 std::vector<std::uint32_t>& visits);

}  // namespace skyroute
