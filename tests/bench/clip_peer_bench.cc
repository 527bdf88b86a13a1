// vlpg-nav's side of server/tools/clip_peer_bench.py (not CI): loads a .safetensors CLIP as the
// service does (ClipEncoder: mapped weights, packed kernels, identity hash), reports the load
// time and memory, then answers commands on stdin, one JSON line each:
//   image <chw.f32> <reps>   encode_image of a preprocessed CHW float32 image
//   dense <chw.f32> <reps>   MaskCLIP dense features of it
//   text <id,id,...> <reps>  encode_text of context_length token ids
// Each answer holds the per-repetition process CPU and wall times (ms) and the first result.
// Usage: clip_peer_bench <weights.safetensors> <bpe_simple_vocab_16e6.txt.gz> [threads]
#include <time.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/perception/clip/clip_encoder.h"

namespace vlpg {
namespace {

// CPU time of the whole process: with clip threads > 1 the pass runs on several threads.
double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double wall_ms() {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// The value of 'key' (e.g. "VmHWM:") in /proc/self/status, in KiB.
long status_kib(const std::string& key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(key.size()));
  }
  return -1;
}

std::string json_list(const std::vector<double>& values) {
  std::ostringstream out;
  out.precision(9);
  out << '[';
  for (size_t i = 0; i < values.size(); ++i) out << (i ? "," : "") << values[i];
  out << ']';
  return out.str();
}

ClipImage read_image(const std::string& path, int resolution) {
  ClipImage image{resolution, std::vector<float>(size_t{3} * resolution * resolution)};
  std::ifstream file(path, std::ios::binary);
  file.read(reinterpret_cast<char*>(image.chw.data()),
            static_cast<std::streamsize>(image.chw.size() * sizeof(float)));
  if (!file) throw std::runtime_error(path + ": not a " + std::to_string(resolution) + " px image");
  return image;
}

std::vector<int> parse_ids(const std::string& list) {
  std::vector<int> ids;
  std::stringstream in(list);
  for (std::string id; std::getline(in, id, ',');) ids.push_back(std::stoi(id));
  return ids;
}

// Runs 'fn' 'reps' times and prints the answer line with the values of the first run.
template <typename Fn>
void run(int reps, Fn fn) {
  std::vector<double> cpu, wall, first;
  for (int r = 0; r < reps; ++r) {
    const double c0 = process_cpu_ms(), w0 = wall_ms();
    const RowMatrix result = fn();
    cpu.push_back(process_cpu_ms() - c0);
    wall.push_back(wall_ms() - w0);
    if (r == 0) first.assign(result.data(), result.data() + result.size());
  }
  std::cout << "{\"cpu_ms\":" << json_list(cpu) << ",\"wall_ms\":" << json_list(wall)
            << ",\"values\":" << json_list(first) << "}" << std::endl;
}

int serve(int argc, char** argv) {
  ClipEncoderOptions options;
  options.weights = argv[1];
  options.vocab = argv[2];
  options.model.num_threads = argc > 3 ? std::stoi(argv[3]) : 1;
  const long rss_before = status_kib("VmRSS:");
  const double c0 = process_cpu_ms(), w0 = wall_ms();
  const ClipEncoder encoder(options);
  const ClipModel& model = encoder.model();
  std::cout << "{\"load_wall_s\":" << (wall_ms() - w0) * 1e-3
            << ",\"load_cpu_s\":" << (process_cpu_ms() - c0) * 1e-3
            << ",\"rss_before_kib\":" << rss_before << ",\"vm_hwm_kib\":" << status_kib("VmHWM:")
            << ",\"vm_rss_kib\":" << status_kib("VmRSS:") << ",\"simd\":\""
            << simd_level_name(model.simd_level()) << "\",\"id\":\"" << encoder.id() << "\"}"
            << std::endl;
  for (std::string command, argument; std::cin >> command >> argument;) {
    int reps = 1;
    std::cin >> reps;
    if (command == "image" || command == "dense") {
      const ClipImage image = read_image(argument, model.config().image_resolution);
      if (command == "image") {
        run(reps, [&] { return RowMatrix(model.encode_image(image).transpose()); });
      } else {
        run(reps, [&] { return model.dense_features(image); });
      }
    } else if (command == "text") {
      const std::vector<int> tokens = parse_ids(argument);
      run(reps, [&] { return RowMatrix(model.encode_text(tokens).transpose()); });
    } else {
      std::cout << "{\"error\":\"unknown command " << command << "\"}" << std::endl;
    }
  }
  return 0;
}

}  // namespace
}  // namespace vlpg

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s <weights.safetensors> <vocab.txt.gz> [threads]\n", argv[0]);
    return 2;
  }
  return vlpg::serve(argc, argv);
}
