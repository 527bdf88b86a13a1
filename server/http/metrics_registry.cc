#include "server/http/metrics_registry.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vlpg::server::http {
namespace {

bool valid_name(const std::string& name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':';
  });
}

std::string escape_label(const std::string& value) {
  std::string out;
  for (char c : value) {
    if (c == '\\' || c == '"') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out;
}

// {a="x",b="y"} or "" for no labels; 'extra' is appended (the histogram's le).
std::string render_labels(const Labels& labels, const std::string& extra = "") {
  if (labels.empty() && extra.empty()) return "";
  std::string out = "{";
  for (const auto& [k, v] : labels) {
    if (out.size() > 1) out += ',';
    out += k + "=\"" + escape_label(v) + "\"";
  }
  if (!extra.empty()) out += (out.size() > 1 ? "," : "") + extra;
  return out + "}";
}

std::string number(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "+Inf" : "-Inf";
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);  // Shortest round-trip form.
  return std::string(buf, result.ptr);
}

const char* type_name(int type) {
  switch (type) {
    case 0:
      return "counter";
    case 1:
      return "gauge";
    default:
      return "histogram";
  }
}

}  // namespace

Histogram::Histogram(std::vector<double> bounds)
    : bounds_(std::move(bounds)),
      buckets_(std::make_unique<std::atomic<std::uint64_t>[]>(bounds_.size() + 1)) {
  if (!std::is_sorted(bounds_.begin(), bounds_.end())) {
    throw std::invalid_argument("Histogram: bucket bounds must be ascending");
  }
}

void Histogram::observe(double value) {
  const auto it = std::lower_bound(bounds_.begin(), bounds_.end(), value);
  buckets_[static_cast<std::size_t>(it - bounds_.begin())].fetch_add(1, std::memory_order_relaxed);
  sum_.fetch_add(value, std::memory_order_relaxed);
  count_.fetch_add(1, std::memory_order_relaxed);
}

std::vector<std::uint64_t> Histogram::bucket_counts() const {
  std::vector<std::uint64_t> counts(bounds_.size() + 1);
  for (std::size_t i = 0; i < counts.size(); ++i) {
    counts[i] = buckets_[i].load(std::memory_order_relaxed);
  }
  return counts;
}

std::vector<double> MetricsRegistry::default_latency_buckets() {
  return {0.0001, 0.00025, 0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 1.0, 2.5};
}

MetricsRegistry::Series& MetricsRegistry::series(const std::string& name, const std::string& help,
                                                 Type type, const Labels& labels) {
  if (!valid_name(name)) throw std::invalid_argument("metric name '" + name + "' is malformed");
  for (const auto& [k, v] : labels) {
    if (!valid_name(k) || k == "le") {
      throw std::invalid_argument("metric " + name + ": label name '" + k + "' is malformed");
    }
  }
  auto [it, created] = families_.try_emplace(name, Family{type, help, {}});
  if (!created && it->second.type != type) {
    throw std::invalid_argument("metric " + name + " already exists with another type");
  }
  return it->second.series[render_labels(labels)];
}

Counter& MetricsRegistry::counter(const std::string& name, const std::string& help,
                                  const Labels& labels) {
  const std::lock_guard lock(mutex_);
  Series& s = series(name, help, Type::kCounter, labels);
  if (s.read) throw std::invalid_argument("metric " + name + " is a callback counter");
  if (!s.counter) s.counter = std::make_unique<Counter>();
  return *s.counter;
}

Gauge& MetricsRegistry::gauge(const std::string& name, const std::string& help,
                              const Labels& labels) {
  const std::lock_guard lock(mutex_);
  Series& s = series(name, help, Type::kGauge, labels);
  if (s.read) throw std::invalid_argument("metric " + name + " is a callback gauge");
  if (!s.gauge) s.gauge = std::make_unique<Gauge>();
  return *s.gauge;
}

Histogram& MetricsRegistry::histogram(const std::string& name, const std::string& help,
                                      const std::vector<double>& bounds, const Labels& labels) {
  const std::lock_guard lock(mutex_);
  Series& s = series(name, help, Type::kHistogram, labels);
  if (!s.histogram) s.histogram = std::make_unique<Histogram>(bounds);
  return *s.histogram;
}

void MetricsRegistry::gauge_callback(const std::string& name, const std::string& help,
                                     std::function<double()> read, const Labels& labels) {
  const std::lock_guard lock(mutex_);
  Series& s = series(name, help, Type::kGauge, labels);
  if (s.gauge) throw std::invalid_argument("metric " + name + " is a plain gauge");
  s.read = std::move(read);
}

void MetricsRegistry::counter_callback(const std::string& name, const std::string& help,
                                       std::function<double()> read, const Labels& labels) {
  const std::lock_guard lock(mutex_);
  Series& s = series(name, help, Type::kCounter, labels);
  if (s.counter) throw std::invalid_argument("metric " + name + " is a plain counter");
  s.read = std::move(read);
}

std::string MetricsRegistry::render() const {
  const std::lock_guard lock(mutex_);
  std::ostringstream out;
  for (const auto& [name, family] : families_) {
    out << "# HELP " << name << ' ' << family.help << '\n'
        << "# TYPE " << name << ' ' << type_name(static_cast<int>(family.type)) << '\n';
    for (const auto& [labels, s] : family.series) {
      if (s.counter) out << name << labels << ' ' << s.counter->value() << '\n';
      if (s.gauge) out << name << labels << ' ' << number(s.gauge->value()) << '\n';
      if (s.read) out << name << labels << ' ' << number(s.read()) << '\n';
      if (!s.histogram) continue;
      // 'labels' is "{...}" or empty; splice le into it.
      const std::string inner = labels.empty() ? "" : labels.substr(1, labels.size() - 2) + ",";
      const std::vector<std::uint64_t> counts = s.histogram->bucket_counts();
      std::uint64_t cumulative = 0;
      for (std::size_t i = 0; i < counts.size(); ++i) {
        cumulative += counts[i];
        const std::string le =
            i < s.histogram->bounds().size() ? number(s.histogram->bounds()[i]) : "+Inf";
        out << name << "_bucket{" << inner << "le=\"" << le << "\"} " << cumulative << '\n';
      }
      out << name << "_sum" << labels << ' ' << number(s.histogram->sum()) << '\n'
          << name << "_count" << labels << ' ' << s.histogram->count() << '\n';
    }
  }
  return out.str();
}

}  // namespace vlpg::server::http
