#include "deep_learner/dqn_learner.h"

#include <deque>

#include "deep_learner/deep_network.h"
#include "learner/deep_inputs.h"
#include "learner/exploration.h"
#include "learner/shaping.h"

namespace skyroute {
namespace {

// The replay memory: a ring of transitions with their n-step returns, in plain arrays
// (a torch op per field and step cost more than the copies); a minibatch is gathered
// into tensors.
struct Replay {
  Replay(int slots, int width_)
      : width(width_),
        capacity(slots),
        inputs(static_cast<std::size_t>(slots) * width_),
        next_inputs(static_cast<std::size_t>(slots) * width_),
        actions(static_cast<std::size_t>(slots)),
        returns(static_cast<std::size_t>(slots)),
        discounts(static_cast<std::size_t>(slots)) {}
  static constexpr std::uint64_t bytesPerSlot(int width) {
    return 2 * static_cast<std::uint64_t>(width) * sizeof(float) + sizeof(long) + 2 * sizeof(float);
  }
  int width, capacity;
  std::vector<float> inputs, next_inputs;
  std::vector<long> actions;
  std::vector<float> returns, discounts;
  int size = 0;
  int next = 0;  // the slot written next
};

// Rows `picks` of `rows` (each `width` long) as a tensor.
torch::Tensor gatherRows(const std::vector<float>& rows, int width,
                         const std::vector<long>& picks) {
  std::vector<float> batch(picks.size() * static_cast<std::size_t>(width));
  for (std::size_t i = 0; i < picks.size(); ++i) {
    const auto from = rows.begin() + picks[i] * width;
    std::copy(from, from + width, batch.begin() + static_cast<long>(i) * width);
  }
  return floatRows(batch.data(), static_cast<int>(picks.size()), width);
}

template <typename T>
torch::Tensor gather(const std::vector<T>& values, const std::vector<long>& picks) {
  std::vector<T> batch;
  batch.reserve(picks.size());
  for (const long p : picks) batch.push_back(values[static_cast<std::size_t>(p)]);
  return torch::tensor(batch);
}

}  // namespace

struct DqnLearner::Impl : DeepBasis {
  struct Step {
    std::vector<float> inputs;
    int action = 0;
    double reward = 0.0;  // shaped and scaled
  };
  struct EnvContext {
    std::vector<float> inputs;  // of the current observation
    int action = 0;
    double potential = 0.0;
    double epsilon = 0.0;
    std::deque<Step> pending;  // the last steps, not yet n long
  };

  Impl(const Scenario& scenario, int world_states, int action_count, std::uint64_t seed, int envs)
      : DeepBasis(scenario, world_states, action_count, seed),
        epsilon_spec(scenario.learning.epsilon),
        online(inputs.size(), spec.hidden, actions, init),
        target(inputs.size(), spec.hidden, actions, init),
        optimizer(online->parameters(), torch::optim::AdamOptions(spec.learning_rate)),
        replay(spec.replay_size, inputs.size()),
        exploration(seed, "learner.exploration"),
        sampling(seed, "learner.replay"),
        context(static_cast<std::size_t>(envs)) {
    copyParameters(*online, *target);
  }

  EpsilonSpec epsilon_spec;
  // Evaluating a network (greedyAction, stateValues) does not change the learner.
  mutable DuelingQ online, target;
  torch::optim::Adam optimizer;
  Replay replay;
  EpsilonGreedy exploration;
  Rng sampling;
  std::vector<EnvContext> context;
  long long steps = 0, updates = 0;
  mutable std::vector<double> shared;  // sharedValues(), as last read

  std::vector<double> qValues(const std::vector<float>& x) {
    const torch::NoGradGuard no_grad;
    const torch::Tensor q = online->forward(floatRows(x.data(), 1, inputs.size()));
    const float* row = q.data_ptr<float>();
    return std::vector<double>(row, row + actions);
  }
  int act(EnvContext& c) {
    exploration.setEpsilon(c.epsilon);
    return exploration.choose(qValues(c.inputs).data(), actions);
  }
  void store(const std::vector<float>& from, int action, double n_step_return,
             const std::vector<float>& to, double discount);
  // The oldest pending step's n-step transition to `to`; `terminal` ends the return.
  void storeOldest(EnvContext& c, const std::vector<float>& to, bool terminal);
  void learnFromReplay();
};

void DqnLearner::Impl::store(const std::vector<float>& from, int action, double n_step_return,
                             const std::vector<float>& to, double discount) {
  const auto slot = static_cast<std::size_t>(replay.next);
  std::copy(from.begin(), from.end(),
            replay.inputs.begin() + static_cast<long>(slot) * replay.width);
  std::copy(to.begin(), to.end(),
            replay.next_inputs.begin() + static_cast<long>(slot) * replay.width);
  replay.actions[slot] = action;
  replay.returns[slot] = static_cast<float>(n_step_return);
  replay.discounts[slot] = static_cast<float>(discount);
  replay.next = (replay.next + 1) % replay.capacity;
  replay.size = std::min(replay.size + 1, replay.capacity);
}

void DqnLearner::Impl::storeOldest(EnvContext& c, const std::vector<float>& to, bool terminal) {
  double n_step_return = 0.0, discount = 1.0;
  for (const Step& s : c.pending) {
    n_step_return += discount * s.reward;
    discount *= gamma;
  }
  store(c.pending.front().inputs, c.pending.front().action, n_step_return, to,
        terminal ? 0.0 : discount);
  c.pending.pop_front();
}

void DqnLearner::Impl::learnFromReplay() {
  std::vector<long> picks(static_cast<std::size_t>(spec.batch_size));
  for (long& p : picks) p = sampling.below(static_cast<std::uint32_t>(replay.size));
  const torch::Tensor x = gatherRows(replay.inputs, replay.width, picks);
  const torch::Tensor a = gather(replay.actions, picks).unsqueeze(1);
  torch::Tensor y;
  {
    const torch::NoGradGuard no_grad;
    const torch::Tensor next = gatherRows(replay.next_inputs, replay.width, picks);
    // Double DQN: the online network picks the next action, the target network values it.
    const torch::Tensor best = online->forward(next).argmax(1, /*keepdim=*/true);
    const torch::Tensor next_q = target->forward(next).gather(1, best).squeeze(1);
    y = gather(replay.returns, picks) + gather(replay.discounts, picks) * next_q;
  }
  const torch::Tensor q = online->forward(x).gather(1, a).squeeze(1);
  const torch::Tensor loss = torch::smooth_l1_loss(q, y);
  optimizer.zero_grad();
  loss.backward();
  torch::nn::utils::clip_grad_norm_(online->parameters(), 10.0);
  optimizer.step();
  ++updates;
}

DqnLearner::DqnLearner(const Scenario& scenario, int world_states, int actions, std::uint64_t seed,
                       int envs) {
  useOneTorchThread();
  impl_ = std::make_unique<Impl>(scenario, world_states, actions, seed, envs);
}

DqnLearner::~DqnLearner() = default;

int DqnLearner::envs() const {
  return static_cast<int>(impl_->context.size());
}

int DqnLearner::beginEpisode(int env, int episode, const Observation& first) {
  Impl::EnvContext& c = impl_->context[static_cast<std::size_t>(env)];
  c.epsilon = epsilonAt(impl_->epsilon_spec, episode);
  c.pending.clear();
  c.inputs = impl_->measure(first);
  c.potential = impl_->shaping.at(first);
  c.action = impl_->act(c);
  return c.action;
}

int DqnLearner::observe(int env, double reward, const Observation& next, bool terminated,
                        bool truncated) {
  Impl& m = *impl_;
  Impl::EnvContext& c = m.context[static_cast<std::size_t>(env)];
  c.pending.push_back({c.inputs, c.action, m.learnedReward(reward, c.potential, next, terminated)});
  std::vector<float> next_inputs = m.measure(next);
  if (static_cast<int>(c.pending.size()) == m.spec.n_step)
    m.storeOldest(c, next_inputs, terminated);
  if (terminated || truncated) {
    while (!c.pending.empty()) m.storeOldest(c, next_inputs, terminated);
  }
  ++m.steps;
  if (m.steps >= m.spec.warmup && m.replay.size >= m.spec.batch_size &&
      m.steps % m.spec.train_every == 0) {
    m.learnFromReplay();
  }
  if (m.steps % m.spec.target_update == 0) copyParameters(*m.online, *m.target);
  if (terminated || truncated) return -1;
  c.inputs = std::move(next_inputs);
  c.potential = m.shaping.at(next);
  c.action = m.act(c);
  return c.action;
}

int DqnLearner::greedyAction(const Observation& observation) const {
  const std::vector<double> q = impl_->qValues(impl_->encode(observation));
  return static_cast<int>(std::max_element(q.begin(), q.end()) - q.begin());
}

double DqnLearner::explorationRate(int env) const {
  return impl_->context[static_cast<std::size_t>(env)].epsilon;
}

std::vector<double> DqnLearner::stateValues() const {
  const Impl& m = *impl_;
  return valuesOfStates(m.inputs, m.shaping, m.reward_scale, [&](const torch::Tensor& x) {
    return std::get<0>(m.online->forward(x).max(1));
  });
}

std::uint64_t DqnLearner::memoryBytes() const {
  const Impl& m = *impl_;
  // Online and target parameters, the online gradients and Adam's two moments.
  const std::uint64_t networks = parameterBytes(*m.online, 5);
  const std::uint64_t replay =
      static_cast<std::uint64_t>(m.replay.capacity) * Replay::bytesPerSlot(m.inputs.size());
  return networks + replay + m.inputs.memoryBytes();
}

std::uint64_t DqnLearner::plannedMemoryBytes(const Scenario& scenario, int world_states,
                                             int actions) {
  const DeepSpec spec = readDeepSpec(scenario);
  const DeepInputs inputs(scenario, world_states, actions);
  Rng init(0, "learner.init");
  const DuelingQ network(inputs.size(), spec.hidden, actions, init);
  return parameterBytes(*network, 5) +
         static_cast<std::uint64_t>(spec.replay_size) * Replay::bytesPerSlot(inputs.size()) +
         inputs.memoryBytes();
}

std::string DqnLearner::weights() const {
  return stateDictBytes(*impl_->online);
}

const std::vector<double>* DqnLearner::sharedValues() const {
  impl_->shared = flatParameters(*impl_->online);
  return &impl_->shared;
}

void DqnLearner::adoptValues(const std::vector<std::uint32_t>& entries,
                             const std::vector<double>& values) {
  setFlatParameters(*impl_->online, entries, values);
  copyParameters(*impl_->online, *impl_->target);
}

long long DqnLearner::updates() const {
  return impl_->updates;
}

}  // namespace skyroute
