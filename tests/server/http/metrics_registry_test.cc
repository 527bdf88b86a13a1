#include "server/http/metrics_registry.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace vlpg::server::http {
namespace {

TEST(MetricsRegistryTest, RendersCountersGaugesAndCallbacksInTextFormat) {
  MetricsRegistry m;
  m.counter("requests_total", "Requests.", {{"route", "/a"}, {"status", "200"}}).increment(3);
  m.counter("requests_total", "Requests.", {{"route", "/a"}, {"status", "200"}}).increment();
  m.gauge("temperature", "Degrees.").set(-1.5);
  m.gauge_callback("nodes", "Nodes.", [] { return 42.0; });
  m.counter_callback("dropped_total", "Dropped.", [] { return 7.0; }, {{"topic", "pose"}});
  const std::string text = m.render();
  EXPECT_NE(text.find("# HELP requests_total Requests.\n# TYPE requests_total counter\n"
                      "requests_total{route=\"/a\",status=\"200\"} 4\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("# TYPE temperature gauge\ntemperature -1.5\n"), std::string::npos);
  EXPECT_NE(text.find("nodes 42\n"), std::string::npos);
  EXPECT_NE(text.find("# TYPE dropped_total counter\ndropped_total{topic=\"pose\"} 7\n"),
            std::string::npos);
}

TEST(MetricsRegistryTest, HistogramBucketsAreCumulativeWithSumAndCount) {
  MetricsRegistry m;
  Histogram& h = m.histogram("latency_seconds", "Latency.", {0.1, 1.0}, {{"route", "/x"}});
  h.observe(0.05);
  h.observe(0.1);  // Upper bounds are inclusive.
  h.observe(0.5);
  h.observe(3.0);
  const std::string text = m.render();
  EXPECT_NE(text.find("latency_seconds_bucket{route=\"/x\",le=\"0.1\"} 2\n"
                      "latency_seconds_bucket{route=\"/x\",le=\"1\"} 3\n"
                      "latency_seconds_bucket{route=\"/x\",le=\"+Inf\"} 4\n"
                      "latency_seconds_sum{route=\"/x\"} 3.65\n"
                      "latency_seconds_count{route=\"/x\"} 4\n"),
            std::string::npos)
      << text;
}

TEST(MetricsRegistryTest, EscapesLabelValuesAndRejectsBadNamesAndTypeClashes) {
  MetricsRegistry m;
  m.counter("c_total", "C.", {{"path", "a\"b\\c"}}).increment();
  EXPECT_NE(m.render().find("c_total{path=\"a\\\"b\\\\c\"} 1"), std::string::npos);
  EXPECT_THROW(m.gauge("c_total", "C."), std::invalid_argument);
  EXPECT_THROW(m.counter("1bad", "B."), std::invalid_argument);
  EXPECT_THROW(m.counter("ok_total", "B.", {{"le", "x"}}), std::invalid_argument);
}

}  // namespace
}  // namespace vlpg::server::http
