#ifndef VLPG_SERVER_HTTP_METRICS_REGISTRY_H_
#define VLPG_SERVER_HTTP_METRICS_REGISTRY_H_

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace vlpg::server::http {

// Label name/value pairs of one time series, e.g. {{"route", "/healthz"}, {"status", "200"}}.
using Labels = std::vector<std::pair<std::string, std::string>>;

// A monotonically increasing count.
class Counter {
 public:
  void increment(std::uint64_t by = 1) { value_.fetch_add(by, std::memory_order_relaxed); }
  std::uint64_t value() const { return value_.load(std::memory_order_relaxed); }

 private:
  std::atomic<std::uint64_t> value_{0};
};

// A value that goes up and down.
class Gauge {
 public:
  void set(double v) { value_.store(v, std::memory_order_relaxed); }
  void add(double by) { value_.fetch_add(by, std::memory_order_relaxed); }
  double value() const { return value_.load(std::memory_order_relaxed); }

 private:
  std::atomic<double> value_{0.0};
};

// Observations counted into cumulative buckets with upper bounds 'bounds' (ascending), plus
// their sum and count (Prometheus histogram).
class Histogram {
 public:
  explicit Histogram(std::vector<double> bounds);
  void observe(double value);

  const std::vector<double>& bounds() const { return bounds_; }
  // Observations <= bounds()[i] (non-cumulative per bucket; the last is +Inf).
  std::vector<std::uint64_t> bucket_counts() const;
  double sum() const { return sum_.load(std::memory_order_relaxed); }
  std::uint64_t count() const { return count_.load(std::memory_order_relaxed); }

 private:
  std::vector<double> bounds_;
  std::unique_ptr<std::atomic<std::uint64_t>[]> buckets_;  // bounds_.size() + 1 (+Inf).
  std::atomic<double> sum_{0.0};
  std::atomic<std::uint64_t> count_{0};
};

// The service's metrics, rendered in the Prometheus text exposition format (version 0.0.4).
// Metrics are created on first use and live as long as the registry; the references returned
// stay valid, so hot paths look a series up once and keep it. Thread-safe.
class MetricsRegistry {
 public:
  // Request latency buckets, seconds (100 us .. 2.5 s).
  static std::vector<double> default_latency_buckets();

  // The series 'name'{'labels'}; 'help' is the family's HELP text (the first one given wins).
  // Throws std::invalid_argument for a malformed name or a name already used by another type.
  Counter& counter(const std::string& name, const std::string& help, const Labels& labels = {});
  Gauge& gauge(const std::string& name, const std::string& help, const Labels& labels = {});
  Histogram& histogram(const std::string& name, const std::string& help,
                       const std::vector<double>& bounds, const Labels& labels = {});
  // A gauge read by calling 'read' at render time (e.g. the graph's size under its lock).
  // 'read' must be thread-safe and must not call back into the registry.
  void gauge_callback(const std::string& name, const std::string& help,
                      std::function<double()> read, const Labels& labels = {});
  // A counter read by calling 'read' at render time (a count kept elsewhere, e.g. the stream
  // hub's dropped messages); same contract as gauge_callback().
  void counter_callback(const std::string& name, const std::string& help,
                        std::function<double()> read, const Labels& labels = {});

  std::string render() const;

 private:
  enum class Type { kCounter, kGauge, kHistogram };
  struct Series {
    std::unique_ptr<Counter> counter;
    std::unique_ptr<Gauge> gauge;
    std::unique_ptr<Histogram> histogram;
    std::function<double()> read;
  };
  struct Family {
    Type type;
    std::string help;
    std::map<std::string, Series> series;  // By rendered label set.
  };

  Series& series(const std::string& name, const std::string& help, Type type, const Labels& labels);

  mutable std::mutex mutex_;
  std::map<std::string, Family> families_;
};

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_METRICS_REGISTRY_H_
