// A network link with faults, for the namespace tests on a kernel without netem: a TUN
// device in each of two network namespaces, and this process forwarding every IP packet
// between them, dropping, delaying, reordering or cutting as asked. The faults are drawn
// from a seeded generator, so a test's faults are the same every time.
//
//   fault_relay --ns-a /run/netns/A --tun-a tfA --ns-b /run/netns/B --tun-b tfB
//               [--loss 0.05] [--delay-ms 100] [--reorder 0.01] [--seed 1]
//
// It prints "ready" once both devices exist (the caller then gives them addresses and
// brings them up). SIGUSR1 cuts the link (every packet dropped, both ways) and SIGUSR2
// mends it, so a test cuts a link for exactly as long as it wants. SIGTERM ends it, with
// the counts on stderr.
#include <fcntl.h>
#include <linux/if.h>
#include <linux/if_tun.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <queue>
#include <random>
#include <string>
#include <vector>

namespace {

volatile sig_atomic_t cut = 0;
volatile sig_atomic_t stopping = 0;

// A TUN device (IP packets, no extra header) made in the network namespace `ns`.
int tunIn(const std::string& ns, const std::string& name) {
  const int here = open("/proc/self/ns/net", O_RDONLY);
  const int there = open(ns.c_str(), O_RDONLY);
  if (here < 0 || there < 0 || setns(there, CLONE_NEWNET) != 0) {
    std::fprintf(stderr, "fault_relay: cannot enter %s: %s\n", ns.c_str(), std::strerror(errno));
    std::exit(1);
  }
  const int fd = open("/dev/net/tun", O_RDWR | O_NONBLOCK);
  ifreq request{};
  request.ifr_flags = IFF_TUN | IFF_NO_PI;
  std::strncpy(request.ifr_name, name.c_str(), IFNAMSIZ - 1);
  if (fd < 0 || ioctl(fd, TUNSETIFF, &request) != 0) {
    std::fprintf(stderr, "fault_relay: cannot make %s in %s: %s\n", name.c_str(), ns.c_str(),
                 std::strerror(errno));
    std::exit(1);
  }
  setns(here, CLONE_NEWNET);
  close(here);
  close(there);
  return fd;
}

struct Held {
  std::chrono::steady_clock::time_point due;
  long order;  // ties kept in arrival order
  int to;
  std::vector<char> packet;
  bool operator>(const Held& o) const { return due != o.due ? due > o.due : order > o.order; }
};

struct Options {
  std::string ns_a, tun_a, ns_b, tun_b;
  double loss = 0.0, reorder = 0.0, delay_ms = 0.0;
  unsigned seed = 1;
};

constexpr const char* kUsage =
    "usage: fault_relay --ns-a NS --tun-a NAME --ns-b NS --tun-b NAME [--loss P] "
    "[--delay-ms MS] [--reorder P] [--seed N]\n"
    "Forwards IP packets between a TUN device in each of two network namespaces with the\n"
    "faults asked for; SIGUSR1 cuts the link, SIGUSR2 mends it, SIGTERM ends it.\n";

Options parse(int argc, char** argv) {
  Options o;
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::printf("%s", kUsage);
    std::exit(0);
  }
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--ns-a")
      o.ns_a = value;
    else if (key == "--tun-a")
      o.tun_a = value;
    else if (key == "--ns-b")
      o.ns_b = value;
    else if (key == "--tun-b")
      o.tun_b = value;
    else if (key == "--loss")
      o.loss = std::atof(value.c_str());
    else if (key == "--reorder")
      o.reorder = std::atof(value.c_str());
    else if (key == "--delay-ms")
      o.delay_ms = std::atof(value.c_str());
    else if (key == "--seed")
      o.seed = static_cast<unsigned>(std::atoi(value.c_str()));
    else {
      std::fprintf(stderr, "fault_relay: unknown option %s\n", key.c_str());
      std::exit(2);
    }
  }
  if (o.ns_a.empty() || o.tun_a.empty() || o.ns_b.empty() || o.tun_b.empty()) {
    std::fprintf(stderr, "%s", kUsage);
    std::exit(2);
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parse(argc, argv);
  signal(SIGUSR1, [](int) { cut = 1; });
  signal(SIGUSR2, [](int) { cut = 0; });
  signal(SIGTERM, [](int) { stopping = 1; });
  signal(SIGINT, [](int) { stopping = 1; });
  const int fds[2] = {tunIn(options.ns_a, options.tun_a), tunIn(options.ns_b, options.tun_b)};
  std::printf("ready\n");
  std::fflush(stdout);
  std::mt19937_64 random(options.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::priority_queue<Held, std::vector<Held>, std::greater<Held>> held;
  const auto delay = std::chrono::microseconds(static_cast<long>(options.delay_ms * 1000.0));
  long forwarded = 0, dropped = 0, reordered = 0, order = 0;
  std::vector<char> buffer(65536);
  while (!stopping) {
    const auto now = std::chrono::steady_clock::now();
    while (!held.empty() && held.top().due <= now) {
      const Held& h = held.top();
      if (write(fds[h.to], h.packet.data(), h.packet.size()) > 0) ++forwarded;
      held.pop();
    }
    int wait_ms = 50;
    if (!held.empty()) {
      const auto until =
          std::chrono::duration_cast<std::chrono::milliseconds>(held.top().due - now);
      wait_ms = static_cast<int>(std::max<long>(0, std::min<long>(50, until.count())));
    }
    pollfd polled[2] = {{fds[0], POLLIN, 0}, {fds[1], POLLIN, 0}};
    if (poll(polled, 2, wait_ms) <= 0) continue;
    for (int from = 0; from < 2; ++from) {
      if (!(polled[from].revents & POLLIN)) continue;
      const ssize_t n = read(fds[from], buffer.data(), buffer.size());
      if (n <= 0) continue;
      if (cut || uniform(random) < options.loss) {
        ++dropped;
        continue;
      }
      Held h{std::chrono::steady_clock::now() + delay, order++, 1 - from,
             std::vector<char>(buffer.begin(), buffer.begin() + n)};
      if (uniform(random) < options.reorder) {  // overtaken by the packets of the next 5 ms
        h.due += std::chrono::milliseconds(5);
        ++reordered;
      }
      held.push(std::move(h));
    }
  }
  std::fprintf(stderr, "fault_relay: %ld packets forwarded, %ld dropped, %ld reordered\n",
               forwarded, dropped, reordered);
  return 0;
}
