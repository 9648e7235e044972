// The networks of the deep learners and what they share, on PyTorch's C++ API (Debian's
// libtorch 1.13, CPU). Only the deep learners' sources include this header, so the rest
// of the tree builds without torch's headers.
//
// Reproducible bits: every layer starts from the learner's own seeded stream
// ("learner.init") with PyTorch's default bounds, U(-1/sqrt(fan_in), 1/sqrt(fan_in)) for
// weights and biases (nn.Linear's kaiming_uniform_(a = sqrt 5)), never from torch's
// global generator; torch runs on one thread (its CPU kernels then sum in a fixed order),
// and the learners draw their own exploration and minibatches.
//
// The weights leave as a state dict in torch.save's format (torch::pickle_save), keyed
// by the names of the Python modules in docs/deep_learners.md, so
//   model.load_state_dict(torch.load("dqn-seed1.pt"))
// picks them up in Python.
#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/rng.h"
#include "deep_learner/deep_spec.h"
#include "learner/deep_inputs.h"
#include "learner/shaping.h"

namespace skyroute {

// One intra-op thread for the whole process (a process-wide torch setting), and one
// OpenBLAS thread, set once.
void useOneTorchThread();
// The threads OpenBLAS splits a product over now; -1 when no OpenBLAS is loaded.
int openBlasThreads();

// nn.Linear(in, out) with PyTorch's default bounds, drawn from `init`.
torch::nn::Linear seededLinear(int in, int out, Rng& init);

// Two hidden ReLU layers and a linear output: the PPO actor and critic.
struct MlpImpl : torch::nn::Module {
  MlpImpl(int inputs, int hidden, int outputs, Rng& init);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Linear hidden1{nullptr}, hidden2{nullptr}, output{nullptr};
};
TORCH_MODULE(Mlp);

// The dueling architecture (Wang et al. 2016): Q(s, a) = V(s) + A(s, a) - mean_b A(s, b)
// over a shared trunk of two hidden ReLU layers.
struct DuelingQImpl : torch::nn::Module {
  DuelingQImpl(int inputs, int hidden, int actions, Rng& init);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Linear hidden1{nullptr}, hidden2{nullptr}, value{nullptr}, advantage{nullptr};
};
TORCH_MODULE(DuelingQ);

// `rows` x `cols` floats as a tensor (copied).
torch::Tensor floatRows(const float* data, int rows, int cols);
// The parameters of `module` by name, in torch.save's format.
std::string stateDictBytes(const torch::nn::Module& module);
// Bytes of the parameters of `module`, times `copies` (gradients, Adam's two moments).
std::uint64_t parameterBytes(const torch::nn::Module& module, int copies = 1);
// What both deep learners hold besides their networks: the scenario's parameters, the
// inputs, the shaping potential, the reward scale and the stream the networks start
// from (which each learner's networks draw from in their construction order).
struct DeepBasis {
  DeepBasis(const Scenario& scenario, int world_states, int action_count, std::uint64_t seed)
      : spec(readDeepSpec(scenario)),
        gamma(scenario.learning.gamma),
        actions(action_count),
        inputs(scenario, world_states, action_count),
        shaping(scenario),
        reward_scale(deepRewardScale(scenario.rewards)),
        init(seed, "learner.init") {}

  std::vector<float> encode(const Observation& o) const {
    std::vector<float> x(static_cast<std::size_t>(inputs.size()));
    inputs.encode(o, x.data());
    return x;
  }
  // The inputs of an observation flown while learning, whose links are remembered.
  std::vector<float> measure(const Observation& o) {
    inputs.remember(o);
    return encode(o);
  }
  // The reward the networks learn from: shaped, then scaled.
  double learnedReward(double reward, double from_potential, const Observation& to,
                       bool terminated) const {
    return shaping.shape(reward, from_potential, to, terminated, gamma) / reward_scale;
  }

  DeepSpec spec;
  double gamma;
  int actions;
  DeepInputs inputs;
  ShapingPotential shaping;
  double reward_scale;
  Rng init;
};

// V of every world state for stateValues(): `value` maps a batch of inputs (rows of
// encodeState) to one value each, on scaled shaped rewards; the result is on the
// scenario's own rewards (times `reward_scale`, the potential added back).
std::vector<double> valuesOfStates(const DeepInputs& inputs, const ShapingPotential& shaping,
                                   double reward_scale,
                                   const std::function<torch::Tensor(const torch::Tensor&)>& value);
// Copies the parameters of `from` into `to` (same architecture).
void copyParameters(const torch::nn::Module& from, torch::nn::Module& to);
// Every parameter of `module` as one vector (its parameters() in order, each flattened),
// as a federation shares it (Learner::sharedValues); and entries of that vector written
// back (Learner::adoptValues; a value rounds to the parameter's float).
std::vector<double> flatParameters(const torch::nn::Module& module);
void setFlatParameters(torch::nn::Module& module, const std::vector<std::uint32_t>& entries,
                       const std::vector<double>& values);

}  // namespace skyroute
