#include "deep_learner/deep_network.h"

#include <cmath>
#include <mutex>

#include <dlfcn.h>

#include <torch/csrc/jit/serialization/pickle.h>

namespace skyroute {

namespace {

// OpenBLAS's `name`, wherever it was loaded from. Where this code is linked into the
// program, the global scope has it. Where it is the deep learners' module, opened with
// RTLD_LOCAL, libtorch and the BLAS it loaded are in the module's own scope, which
// RTLD_DEFAULT never searches: a look-up through the module's handle searches the module
// and its dependencies.
void* openBlasSymbol(const char* name) {
  if (void* symbol = dlsym(RTLD_DEFAULT, name)) return symbol;
  Dl_info self{};
  if (!dladdr(reinterpret_cast<void*>(&openBlasSymbol), &self) || !self.dli_fname) return nullptr;
  void* handle = dlopen(self.dli_fname, RTLD_LAZY | RTLD_NOLOAD);
  if (!handle) return nullptr;
  void* symbol = dlsym(handle, name);
  dlclose(handle);  // RTLD_NOLOAD took a reference; the module stays open
  return symbol;
}

}  // namespace

void useOneTorchThread() {
  static std::once_flag once;
  std::call_once(once, [] {
    torch::set_num_threads(1);
    // OpenBLAS (libblas.so.3 when installed) would split a product over its own
    // threads: one thread keeps each sum in one order, and learners on several of the
    // process's threads each run their own products.
    using SetThreads = void (*)(int);
    if (auto set = reinterpret_cast<SetThreads>(openBlasSymbol("openblas_set_num_threads"))) set(1);
  });
}

int openBlasThreads() {
  using GetThreads = int (*)();
  const auto get = reinterpret_cast<GetThreads>(openBlasSymbol("openblas_get_num_threads"));
  return get ? get() : -1;
}

torch::nn::Linear seededLinear(int in, int out, Rng& init) {
  torch::nn::Linear layer(in, out);
  const double bound = 1.0 / std::sqrt(static_cast<double>(in));
  const auto draw = [&](torch::Tensor& t) {
    std::vector<float> values(static_cast<std::size_t>(t.numel()));
    for (float& v : values) v = static_cast<float>((2.0 * init.uniform01() - 1.0) * bound);
    const torch::NoGradGuard no_grad;
    t.copy_(torch::from_blob(values.data(), t.sizes(), torch::kFloat32));
  };
  draw(layer->weight);
  draw(layer->bias);
  return layer;
}

MlpImpl::MlpImpl(int inputs, int hidden, int outputs, Rng& init)
    : hidden1(register_module("hidden1", seededLinear(inputs, hidden, init))),
      hidden2(register_module("hidden2", seededLinear(hidden, hidden, init))),
      output(register_module("output", seededLinear(hidden, outputs, init))) {}

torch::Tensor MlpImpl::forward(const torch::Tensor& x) {
  return output(torch::relu(hidden2(torch::relu(hidden1(x)))));
}

DuelingQImpl::DuelingQImpl(int inputs, int hidden, int actions, Rng& init)
    : hidden1(register_module("hidden1", seededLinear(inputs, hidden, init))),
      hidden2(register_module("hidden2", seededLinear(hidden, hidden, init))),
      value(register_module("value", seededLinear(hidden, 1, init))),
      advantage(register_module("advantage", seededLinear(hidden, actions, init))) {}

torch::Tensor DuelingQImpl::forward(const torch::Tensor& x) {
  const torch::Tensor h = torch::relu(hidden2(torch::relu(hidden1(x))));
  const torch::Tensor a = advantage(h);
  return value(h) + a - a.mean(1, /*keepdim=*/true);
}

torch::Tensor floatRows(const float* data, int rows, int cols) {
  return torch::from_blob(const_cast<float*>(data), {rows, cols}, torch::kFloat32).clone();
}

std::string stateDictBytes(const torch::nn::Module& module) {
  c10::Dict<std::string, torch::Tensor> dict;
  for (const auto& p : module.named_parameters()) dict.insert(p.key(), p.value().detach());
  const std::vector<char> bytes = torch::jit::pickle_save(c10::IValue(dict));
  return std::string(bytes.begin(), bytes.end());
}

std::uint64_t parameterBytes(const torch::nn::Module& module, int copies) {
  std::uint64_t bytes = 0;
  for (const auto& p : module.parameters())
    bytes += static_cast<std::uint64_t>(p.numel()) * sizeof(float);
  return bytes * static_cast<std::uint64_t>(copies);
}

void copyParameters(const torch::nn::Module& from, torch::nn::Module& to) {
  const torch::NoGradGuard no_grad;
  const auto source = from.parameters();
  auto target = to.parameters();
  for (std::size_t i = 0; i < source.size(); ++i) target[i].copy_(source[i]);
}

std::vector<double> flatParameters(const torch::nn::Module& module) {
  std::vector<double> flat;
  for (const torch::Tensor& p : module.parameters()) {
    const torch::Tensor values = p.detach().contiguous().to(torch::kFloat);
    const float* data = values.data_ptr<float>();
    flat.insert(flat.end(), data, data + values.numel());
  }
  return flat;
}

void setFlatParameters(torch::nn::Module& module, const std::vector<std::uint32_t>& entries,
                       const std::vector<double>& values) {
  const torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> parameters = module.parameters();
  std::vector<std::int64_t> first(parameters.size() + 1, 0);  // each one's first entry
  for (std::size_t i = 0; i < parameters.size(); ++i)
    first[i + 1] = first[i] + parameters[i].numel();
  std::size_t p = 0;
  for (std::size_t k = 0; k < entries.size(); ++k) {  // entries ascend
    while (first[p + 1] <= static_cast<std::int64_t>(entries[k])) ++p;
    float* data = parameters[p].data_ptr<float>();
    data[static_cast<std::int64_t>(entries[k]) - first[p]] = static_cast<float>(values[k]);
  }
}

}  // namespace skyroute

namespace skyroute {

std::vector<double> valuesOfStates(
    const DeepInputs& inputs, const ShapingPotential& shaping, double reward_scale,
    const std::function<torch::Tensor(const torch::Tensor&)>& value) {
  const int states = inputs.worldStates(), width = inputs.size();
  std::vector<double> values(static_cast<std::size_t>(states));
  constexpr int kChunk = 4096;
  std::vector<float> rows(static_cast<std::size_t>(kChunk) * width);
  const torch::NoGradGuard no_grad;
  for (int first = 0; first < states; first += kChunk) {
    const int count = std::min(kChunk, states - first);
    for (int i = 0; i < count; ++i)
      inputs.encodeState(first + i, &rows[static_cast<std::size_t>(i) * width]);
    const torch::Tensor v = value(floatRows(rows.data(), count, width)).contiguous();
    const float* row_value = v.data_ptr<float>();
    for (int i = 0; i < count; ++i) {
      values[static_cast<std::size_t>(first + i)] =
          row_value[i] * reward_scale + shaping.atState(first + i);
    }
  }
  return values;
}

}  // namespace skyroute
