#include "federated/model_update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "common/little_endian.h"

namespace skyroute {
namespace {

constexpr char kMagic[4] = {'S', 'R', 'F', 'U'};
constexpr std::uint8_t kVersion = 1;
constexpr std::size_t kHeaderBytes = 4 + 4 + 4 + 4 + 8 + 4 + 4;

void appendDouble(std::string& out, double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  appendLittleEndian(out, bits, 8);
}

// Kind 2's values: a float's bits, and the check that the value is one (NaN is: the
// receiver refuses it as for any kind).
void appendFloat(std::string& out, double v) {
  const auto f = static_cast<float>(v);
  if (!std::isnan(v) && static_cast<double>(f) != v)
    throw std::logic_error("a network update's value that is not a float");
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  appendLittleEndian(out, bits, 4);
}

double floatAt(const std::uint8_t* in) {
  const auto bits = static_cast<std::uint32_t>(readLittleEndian(in, 4));
  float f = 0.0f;
  std::memcpy(&f, &bits, sizeof f);
  return static_cast<double>(f);
}

double doubleAt(const std::uint8_t* in) {
  const std::uint64_t bits = readLittleEndian(in, 8);
  double v = 0.0;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

}  // namespace

ModelUpdate updateOf(std::uint32_t learner, std::uint32_t round, std::uint64_t steps,
                     const std::vector<double>& values, const std::vector<std::uint32_t>& visits,
                     const std::vector<double>& known_values,
                     const std::vector<std::uint32_t>& known_visits) {
  ModelUpdate update{learner, round, steps, static_cast<std::uint32_t>(values.size()),
                     false,   {},    {},    {}};
  const bool known = known_values.size() == values.size() && known_visits.size() == values.size();
  std::vector<std::uint32_t> changed;
  if (known) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      // Bit for bit: an entry recomputed to the same value has not changed.
      if (std::memcmp(&values[i], &known_values[i], sizeof(double)) != 0 ||
          visits[i] != known_visits[i])
        changed.push_back(static_cast<std::uint32_t>(i));
    }
  }
  // An index costs 4 bytes more an entry: changed entries pay below 3/4 of the table.
  if (!known || changed.size() * 16 >= values.size() * 12) {
    update.values = values;
    update.visits = visits;
    return update;
  }
  update.changed_only = true;
  update.index = std::move(changed);
  for (std::uint32_t i : update.index) {
    update.values.push_back(values[i]);
    update.visits.push_back(visits[i]);
  }
  return update;
}

namespace {

// The header of an update of `kind` (0 every entry, 1 changed entries, 2 a network).
std::string headerOf(const ModelUpdate& u, std::uint8_t kind) {
  std::string out(kMagic, 4);
  out.push_back(static_cast<char>(kVersion));
  out.push_back(static_cast<char>(kind));
  appendLittleEndian(out, 0, 2);
  appendLittleEndian(out, u.learner, 4);
  appendLittleEndian(out, u.round, 4);
  appendLittleEndian(out, u.steps, 8);
  appendLittleEndian(out, u.pairs, 4);
  appendLittleEndian(out, u.values.size(), 4);
  return out;
}

std::string encodeNetwork(const ModelUpdate& u) {
  if (u.changed_only || u.visits.size() != u.values.size() ||
      std::any_of(u.visits.begin(), u.visits.end(),
                  [&](std::uint32_t n) { return n != u.visits.front(); }))
    throw std::logic_error("a network update is every entry with one visit count");
  std::string out = headerOf(u, 2);
  for (double v : u.values) appendFloat(out, v);
  appendLittleEndian(out, u.visits.empty() ? 0 : u.visits.front(), 4);
  return out;
}

}  // namespace

std::string encodeUpdate(const ModelUpdate& u) {
  if (u.network) return encodeNetwork(u);
  std::string out = headerOf(u, u.changed_only ? 1 : 0);
  for (std::uint32_t i : u.index) appendLittleEndian(out, i, 4);
  for (double v : u.values) appendDouble(out, v);
  for (std::uint32_t n : u.visits) appendLittleEndian(out, n, 4);
  return out;
}

std::size_t wholeTableBytes(std::uint32_t pairs, bool network) {
  if (network) return kHeaderBytes + static_cast<std::size_t>(pairs) * 4 + 4;
  return kHeaderBytes + static_cast<std::size_t>(pairs) * (8 + 4);
}

ModelUpdate decodeUpdate(const std::string& bytes, std::uint32_t pairs) {
  const auto* in = reinterpret_cast<const std::uint8_t*>(bytes.data());
  if (bytes.size() < kHeaderBytes) throw std::invalid_argument("an update shorter than its header");
  if (std::memcmp(in, kMagic, 4) != 0 || in[4] != kVersion || in[5] > 2)
    throw std::invalid_argument("not a model update of version 1");
  ModelUpdate u;
  u.learner = static_cast<std::uint32_t>(readLittleEndian(in + 8, 4));
  u.round = static_cast<std::uint32_t>(readLittleEndian(in + 12, 4));
  u.steps = readLittleEndian(in + 16, 8);
  u.pairs = static_cast<std::uint32_t>(readLittleEndian(in + 24, 4));
  const auto entries = static_cast<std::size_t>(readLittleEndian(in + 28, 4));
  const bool sparse = in[5] == 1;
  u.changed_only = sparse;
  u.network = in[5] == 2;
  if (u.pairs != pairs)
    throw std::invalid_argument("a table of " + std::to_string(u.pairs) + " entries, not " +
                                std::to_string(pairs));
  if (entries > pairs || (!sparse && entries != pairs))
    throw std::invalid_argument("an update of " + std::to_string(entries) +
                                " entries for a table of " + std::to_string(pairs));
  const std::size_t expected = u.network ? wholeTableBytes(pairs, true)
                                         : kHeaderBytes + entries * ((sparse ? 4 : 0) + 8 + 4);
  if (bytes.size() != expected)
    throw std::invalid_argument("an update of " + std::to_string(bytes.size()) + " bytes, not " +
                                std::to_string(expected));
  const std::uint8_t* at = in + kHeaderBytes;
  if (sparse) {
    for (std::size_t k = 0; k < entries; ++k, at += 4) {
      const auto i = static_cast<std::uint32_t>(readLittleEndian(at, 4));
      if (i >= pairs || (!u.index.empty() && i <= u.index.back()))
        throw std::invalid_argument("entry indices out of range or not ascending");
      u.index.push_back(i);
    }
  }
  u.values.resize(entries);
  const std::size_t value_bytes = u.network ? 4 : 8;
  for (std::size_t k = 0; k < entries; ++k, at += value_bytes) {
    u.values[k] = u.network ? floatAt(at) : doubleAt(at);
    if (!std::isfinite(u.values[k])) throw std::invalid_argument("a value that is not finite");
  }
  if (u.network) {
    u.visits.assign(entries, static_cast<std::uint32_t>(readLittleEndian(at, 4)));
    return u;
  }
  u.visits.resize(entries);
  for (std::size_t k = 0; k < entries; ++k, at += 4)
    u.visits[k] = static_cast<std::uint32_t>(readLittleEndian(at, 4));
  return u;
}

void applyUpdate(const ModelUpdate& u, std::vector<double>& values,
                 std::vector<std::uint32_t>& visits) {
  values.resize(u.pairs);
  visits.resize(u.pairs);
  for (std::size_t k = 0; k < u.values.size(); ++k) {
    const std::size_t i = u.changed_only ? u.index[k] : k;
    values[i] = u.values[k];
    visits[i] = u.visits[k];
  }
}

}  // namespace skyroute
