#include "deep_learner/ppo_learner.h"

#include <cmath>

#include "deep_learner/deep_network.h"
#include "learner/deep_inputs.h"
#include "learner/shaping.h"

namespace skyroute {
namespace {

struct ActorCriticImpl : torch::nn::Module {
  ActorCriticImpl(int inputs, int hidden, int actions, Rng& init)
      : actor(register_module("actor", Mlp(inputs, hidden, actions, init))),
        critic(register_module("critic", Mlp(inputs, hidden, 1, init))) {}
  Mlp actor, critic;
};
TORCH_MODULE(ActorCritic);

// One step of an environment as the policy took it.
struct PpoStep {
  std::vector<float> inputs;
  int action = 0;
  float log_prob = 0.0f;   // of `action` under the policy that chose it
  float value = 0.0f;      // V(s) then
  double reward = 0.0;     // shaped and scaled
  bool ended = false;      // the episode ended with this step
  double end_value = 0.0;  // V of the step's next state when it ended by truncation
};

}  // namespace

struct PpoLearner::Impl : DeepBasis {
  struct EnvContext {
    std::vector<float> inputs;  // of the current observation
    int action = 0;
    float log_prob = 0.0f, value = 0.0f;
    double potential = 0.0;
    double off_greedy = 0.0;  // summed over the episode's decisions
    int decisions = 0;
    std::vector<PpoStep> steps;  // since the last update
  };

  Impl(const Scenario& scenario, int world_states, int action_count, std::uint64_t seed, int envs)
      : DeepBasis(scenario, world_states, action_count, seed),
        net(inputs.size(), spec.hidden, actions, init),
        optimizer(net->parameters(), torch::optim::AdamOptions(spec.learning_rate)),
        exploration(seed, "learner.exploration"),
        minibatches(seed, "learner.minibatch"),
        context(static_cast<std::size_t>(envs)) {}

  mutable ActorCritic net;  // evaluating it does not change the learner
  torch::optim::Adam optimizer;
  Rng exploration, minibatches;
  std::vector<EnvContext> context;
  long long collected = 0, updates = 0;

  torch::Tensor row(const std::vector<float>& x) const {
    return floatRows(x.data(), 1, inputs.size());
  }
  float value(const std::vector<float>& x) {
    const torch::NoGradGuard no_grad;
    return net->critic->forward(row(x)).item<float>();
  }
  void choose(EnvContext& c);
  void update();
  // Advantages and returns of one environment's steps; `bootstrap` V of its state now.
  void advantages(const std::vector<PpoStep>& steps, double bootstrap, std::vector<float>& adv,
                  std::vector<float>& ret) const;
  void learnMinibatch(const torch::Tensor& index, const torch::Tensor& x, const torch::Tensor& a,
                      const torch::Tensor& old_log_prob, const torch::Tensor& adv,
                      const torch::Tensor& ret);
};

void PpoLearner::Impl::choose(EnvContext& c) {
  const torch::NoGradGuard no_grad;
  const torch::Tensor log_probs = torch::log_softmax(net->actor->forward(row(c.inputs)), 1);
  const float* lp = log_probs.data_ptr<float>();
  int greedy = 0;
  for (int a = 1; a < actions; ++a)
    if (lp[a] > lp[greedy]) greedy = a;
  c.off_greedy += 1.0 - std::exp(static_cast<double>(lp[greedy]));
  ++c.decisions;
  // Inverse CDF of pi(.|s); an action of probability 0 is never drawn.
  const double u = exploration.uniform01();
  double cumulative = 0.0;
  int action = greedy;
  for (int a = 0; a < actions; ++a) {
    const double p = std::exp(static_cast<double>(lp[a]));
    if (p <= 0.0) continue;
    action = a;
    cumulative += p;
    if (u < cumulative) break;
  }
  c.action = action;
  c.log_prob = lp[action];
  c.value = net->critic->forward(row(c.inputs)).item<float>();
}

void PpoLearner::Impl::advantages(const std::vector<PpoStep>& steps, double bootstrap,
                                  std::vector<float>& adv, std::vector<float>& ret) const {
  double next_value = bootstrap, next_advantage = 0.0;
  std::vector<float> a(steps.size()), r(steps.size());
  for (std::size_t i = steps.size(); i-- > 0;) {
    const PpoStep& s = steps[i];
    if (s.ended) {
      next_value = s.end_value;
      next_advantage = 0.0;
    }
    const double delta = s.reward + gamma * next_value - s.value;
    const double advantage = delta + gamma * spec.gae_lambda * next_advantage;
    a[i] = static_cast<float>(advantage);
    r[i] = static_cast<float>(advantage + s.value);
    next_value = s.value;
    next_advantage = advantage;
  }
  adv.insert(adv.end(), a.begin(), a.end());
  ret.insert(ret.end(), r.begin(), r.end());
}

void PpoLearner::Impl::learnMinibatch(const torch::Tensor& index, const torch::Tensor& x,
                                      const torch::Tensor& a, const torch::Tensor& old_log_prob,
                                      const torch::Tensor& adv, const torch::Tensor& ret) {
  const torch::Tensor xb = x.index_select(0, index), ab = adv.index_select(0, index);
  const torch::Tensor log_probs = torch::log_softmax(net->actor->forward(xb), 1);
  const torch::Tensor log_prob = log_probs.gather(1, a.index_select(0, index).unsqueeze(1));
  const torch::Tensor ratio = torch::exp(log_prob.squeeze(1) - old_log_prob.index_select(0, index));
  const torch::Tensor clipped = torch::clamp(ratio, 1.0 - spec.clip, 1.0 + spec.clip);
  const torch::Tensor policy_loss = -torch::min(ratio * ab, clipped * ab).mean();
  const torch::Tensor v = net->critic->forward(xb).squeeze(1);
  const torch::Tensor value_loss = (ret.index_select(0, index) - v).pow(2).mean();
  const torch::Tensor entropy = -(log_probs.exp() * log_probs).sum(1).mean();
  const torch::Tensor loss = policy_loss + 0.5 * value_loss - spec.entropy * entropy;
  optimizer.zero_grad();
  loss.backward();
  torch::nn::utils::clip_grad_norm_(net->parameters(), 0.5);
  optimizer.step();
}

void PpoLearner::Impl::update() {
  std::vector<float> rows, adv, ret, old_log_prob;
  std::vector<long> taken;
  for (EnvContext& c : context) {
    if (c.steps.empty()) continue;
    // An environment whose episode goes on bootstraps from V of its state now, which
    // its next step starts from.
    const double bootstrap = c.steps.back().ended ? 0.0 : value(c.inputs);
    advantages(c.steps, bootstrap, adv, ret);
    for (const PpoStep& s : c.steps) {
      rows.insert(rows.end(), s.inputs.begin(), s.inputs.end());
      taken.push_back(s.action);
      old_log_prob.push_back(s.log_prob);
    }
    c.steps.clear();
  }
  const int n = static_cast<int>(taken.size());
  const torch::Tensor x = floatRows(rows.data(), n, inputs.size());
  const torch::Tensor a = torch::tensor(taken, torch::kLong);
  const torch::Tensor old = torch::tensor(old_log_prob);
  torch::Tensor advantage = torch::tensor(adv);
  advantage = (advantage - advantage.mean()) / (advantage.std(/*unbiased=*/false) + 1e-8);
  const torch::Tensor returns = torch::tensor(ret);
  std::vector<long> order(static_cast<std::size_t>(n));
  for (int e = 0; e < spec.epochs; ++e) {
    for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
    for (int i = n - 1; i > 0; --i)  // Fisher-Yates, from the learner's own stream
      std::swap(order[static_cast<std::size_t>(i)],
                order[minibatches.below(static_cast<std::uint32_t>(i + 1))]);
    for (int first = 0; first < n; first += spec.batch_size) {
      const int count = std::min(spec.batch_size, n - first);
      const std::vector<long> part(order.begin() + first, order.begin() + first + count);
      learnMinibatch(torch::tensor(part, torch::kLong), x, a, old, advantage, returns);
    }
  }
  collected = 0;
  ++updates;
}

PpoLearner::PpoLearner(const Scenario& scenario, int world_states, int actions, std::uint64_t seed,
                       int envs) {
  useOneTorchThread();
  impl_ = std::make_unique<Impl>(scenario, world_states, actions, seed, envs);
}

PpoLearner::~PpoLearner() = default;

int PpoLearner::envs() const {
  return static_cast<int>(impl_->context.size());
}

int PpoLearner::beginEpisode(int env, int /*episode*/, const Observation& first) {
  Impl::EnvContext& c = impl_->context[static_cast<std::size_t>(env)];
  c.inputs = impl_->measure(first);
  c.potential = impl_->shaping.at(first);
  c.off_greedy = 0.0;
  c.decisions = 0;
  impl_->choose(c);
  return c.action;
}

int PpoLearner::observe(int env, double reward, const Observation& next, bool terminated,
                        bool truncated) {
  Impl& m = *impl_;
  Impl::EnvContext& c = m.context[static_cast<std::size_t>(env)];
  std::vector<float> next_inputs = m.measure(next);
  const bool ended = terminated || truncated;
  PpoStep step{c.inputs,
               c.action,
               c.log_prob,
               c.value,
               m.learnedReward(reward, c.potential, next, terminated),
               ended,
               0.0};
  if (truncated && !terminated) step.end_value = m.value(next_inputs);
  c.steps.push_back(std::move(step));
  if (!ended) {
    c.inputs = std::move(next_inputs);
    c.potential = m.shaping.at(next);
  }
  if (++m.collected >= static_cast<long long>(m.spec.horizon) * envs()) m.update();
  if (ended) return -1;
  m.choose(c);
  return c.action;
}

int PpoLearner::greedyAction(const Observation& observation) const {
  const std::vector<float> x = impl_->encode(observation);
  const torch::NoGradGuard no_grad;
  return static_cast<int>(impl_->net->actor->forward(impl_->row(x)).argmax(1).item<long>());
}

double PpoLearner::explorationRate(int env) const {
  const Impl::EnvContext& c = impl_->context[static_cast<std::size_t>(env)];
  return c.decisions > 0 ? c.off_greedy / c.decisions : 0.0;
}

std::vector<double> PpoLearner::stateValues() const {
  const Impl& m = *impl_;
  return valuesOfStates(m.inputs, m.shaping, m.reward_scale, [&](const torch::Tensor& x) {
    return m.net->critic->forward(x).squeeze(1);
  });
}

std::uint64_t PpoLearner::memoryBytes() const {
  const Impl& m = *impl_;
  std::uint64_t steps = 0;
  for (const auto& c : m.context) steps += c.steps.size();
  const std::uint64_t step_bytes = sizeof(PpoStep) + m.inputs.size() * sizeof(float);
  // Parameters, gradients and Adam's two moments.
  return parameterBytes(*m.net, 4) + steps * step_bytes + m.inputs.memoryBytes();
}

std::uint64_t PpoLearner::plannedMemoryBytes(const Scenario& scenario, int world_states,
                                             int actions) {
  const DeepSpec spec = readDeepSpec(scenario);
  const DeepInputs inputs(scenario, world_states, actions);
  Rng init(0, "learner.init");
  const ActorCritic network(inputs.size(), spec.hidden, actions, init);
  return parameterBytes(*network, 4) + inputs.memoryBytes();
}

std::string PpoLearner::weights() const {
  return stateDictBytes(*impl_->net);
}

long long PpoLearner::updates() const {
  return impl_->updates;
}

}  // namespace skyroute
