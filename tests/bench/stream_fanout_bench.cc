// The CPU cost of streaming live probability maps to dashboard clients: the real HttpServer and
// StreamHub on a loopback port, N real WebSocket clients (Beast) subscribed to "map", and a
// publisher that builds and publishes the local search's 6 m x 6 m probability map (120 x 120
// cells at 0.05 m, as the mission service does) at R Hz. Reported as a fraction of one core (the
// process's CPU time minus the clients' threads, over wall time), next to the same run's
// saturation: maps per second the server fans out when the publisher never sleeps.
//   ./build/tests/bench/stream_fanout_bench --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>
#include <time.h>

#include <atomic>
#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <fstream>
#include <memory>
#include <random>
#include <thread>
#include <vector>

#include "core/search/probability_map_snapshot.h"
#include "server/api/mission_json.h"
#include "server/http/http_server.h"

namespace vlpg::server {
namespace {

namespace beast = boost::beast;
namespace net = boost::asio;
using Clock = std::chrono::steady_clock;

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// A dashboard client subscribed to "map": reads until the server closes the stream.
class MapClient {
 public:
  explicit MapClient(unsigned short port) : ws_(ioc_) {
    beast::get_lowest_layer(ws_).connect(
        net::ip::tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
    ws_.handshake("127.0.0.1", "/api/v1/stream");
    ws_.write(net::buffer(std::string(R"({"subscribe":["map"]})")));
    beast::flat_buffer ack;
    ws_.read(ack);
    thread_ = std::thread([this] { run(); });
  }
  ~MapClient() { join(); }
  // Waits for the reader to end (the server closed the stream).
  void join() {
    if (thread_.joinable()) thread_.join();
  }
  std::uint64_t messages() const { return messages_.load(); }
  std::uint64_t bytes() const { return bytes_.load(); }
  double cpu_s() const { return cpu_s_.load(); }

 private:
  void run() {
    const double start = thread_cpu_s();
    beast::flat_buffer buffer;
    beast::error_code ec;
    while (!ec) {
      ws_.read(buffer, ec);
      if (ec) break;
      messages_.fetch_add(1);
      bytes_.fetch_add(buffer.size());
      buffer.consume(buffer.size());
      cpu_s_.store(thread_cpu_s() - start);
    }
    cpu_s_.store(thread_cpu_s() - start);
  }

  net::io_context ioc_;
  beast::websocket::stream<beast::tcp_stream> ws_;
  std::atomic<std::uint64_t> messages_{0};
  std::atomic<std::uint64_t> bytes_{0};
  std::atomic<double> cpu_s_{0.0};
  std::thread thread_;
};

ProbabilityMapSnapshot local_window(std::uint64_t seed) {
  ProbabilityMapSnapshot m;
  m.width = m.height = 120;  // 6 m at 0.05 m per cell (paper Sec. IV-B).
  m.resolution_m = 0.05;
  m.p_l.resize(static_cast<std::size_t>(m.width * m.height));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (float& p : m.p_l) p = u(rng);
  return m;
}

// Publishes at 'hz' (0: as fast as it can) for 'seconds' to 'clients' clients.
void StreamProbabilityMaps(benchmark::State& state) {
  const int clients = static_cast<int>(state.range(0));
  const int hz = static_cast<int>(state.range(1));
  const double seconds = 3.0;
  std::ofstream null("/dev/null");
  http::JsonLog log(null);
  http::MetricsRegistry metrics;
  const http::Router router("");
  auto hub = std::make_shared<http::StreamHub>(http::StreamHubOptions{});
  http::HttpServerOptions options;
  options.port = 0;
  http::HttpServer server(options, router, metrics, hub, log);
  const unsigned short port = server.listen();
  std::thread io([&server] { server.run([](std::string_view) {}); });
  {
    std::vector<std::unique_ptr<MapClient>> readers;
    for (int i = 0; i < clients; ++i) readers.push_back(std::make_unique<MapClient>(port));
    const ProbabilityMapSnapshot window = local_window(1);
    std::uint64_t published = 0;
    const double cpu0 = process_cpu_s();
    const Clock::time_point t0 = Clock::now();
    for (auto _ : state) {
      const Clock::time_point end =
          t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
      Clock::time_point next = t0;
      while (Clock::now() < end) {
        nlohmann::json map = probability_map_json(window);
        map["mission_id"] = 1;
        hub->publish(http::StreamTopic::kMap, map);
        ++published;
        if (hz > 0) {
          next += std::chrono::microseconds(1'000'000 / hz);
          std::this_thread::sleep_until(next);
        }
      }
    }
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    const double cpu = process_cpu_s() - cpu0;
    server.stop();
    io.join();
    double client_cpu = 0.0;
    double delivered = 0.0;
    double bytes = 0.0;
    for (auto& r : readers) {
      r->join();
      client_cpu += r->cpu_s();
      delivered += static_cast<double>(r->messages());
      bytes += static_cast<double>(r->bytes());
    }
    // The server's share: everything but the clients (publisher included: building and
    // serializing the map is the mission service's work).
    state.counters["server_core_fraction"] = (cpu - client_cpu) / wall;
    state.counters["client_core_fraction"] = client_cpu / wall;
    state.counters["published_per_s"] = static_cast<double>(published) / wall;
    state.counters["delivered_per_client_s"] = delivered / clients / wall;
    state.counters["MB_sent_per_s"] = bytes / wall / 1e6;
    state.SetLabel(std::to_string(clients) + " clients, " +
                   (hz > 0 ? std::to_string(hz) + " Hz" : std::string("as fast as possible")));
  }
}

// 20 clients at the dashboard's 10 Hz; then the same clients with the publisher flat out (the
// saturation the 10 Hz figure is a fraction of).
BENCHMARK(StreamProbabilityMaps)
    ->Args({20, 10})
    ->Args({20, 0})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace vlpg::server

BENCHMARK_MAIN();
