#include "server/cli/dataset_command.h"

#include "server/cli/cli_options.h"
#include "server/cli/perception_options.h"

namespace vlpg::server {

std::string dataset_usage() {
  return R"(vlpg-nav dataset render: frames of a world with their ground truth (docs/sim_clip_model.md).
  --world DIR              world folder (default server/worlds/two_bedroom_house)
  --out DIR                dataset folder: frames/, masks/, labels.jsonl (required)
  --frames N               frames to render (default 1000)
  --seed S                 seeds the poses (default 1)
  --trajectory-fraction F  share of frames along an exploration trajectory (default 0.3)
  --test-fraction F        share of 1.5 m tiles whose poses are the test split (default 0.2)

vlpg-nav dataset score: held-out retrieval, detection and speed figures of a CLIP model.
  --frames DIR             a `dataset render` folder (required)
  --split test|train|all   frames scored (default test)
  --vocabulary-from DIR    score only the categories this dataset (the training world) has too
  --max-frames N           frames scored at most (default 300)
  --model FILE             CLIP .safetensors (default: the shipped sim_clip model)
)" + perception_usage();
}

DatasetRenderOptions parse_dataset_render_options(std::span<const std::string> args) {
  DatasetRenderOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    if (i + 1 >= args.size()) throw UsageError("dataset render " + flag + ": missing value");
    const std::string& value = args[++i];
    if (flag == "--world") {
      o.world = value;
    } else if (flag == "--out") {
      o.out = value;
    } else if (flag == "--frames") {
      o.frames = parse_int(flag, value, 1);
    } else if (flag == "--seed") {
      o.seed = static_cast<std::uint64_t>(parse_int(flag, value, 0));
    } else if (flag == "--trajectory-fraction") {
      o.trajectory_fraction = parse_double(flag, value, -1e-12);
    } else if (flag == "--test-fraction") {
      o.test_fraction = parse_double(flag, value, -1e-12);
    } else {
      throw UsageError("dataset render: unknown flag '" + flag + "'; see vlpg-nav dataset --help");
    }
  }
  if (o.out.empty()) throw UsageError("dataset render: --out DIR is required");
  if (o.trajectory_fraction > 1.0 || o.test_fraction > 1.0) {
    throw UsageError("dataset render: --trajectory-fraction and --test-fraction are in [0, 1]");
  }
  return o;
}

DatasetScoreOptions parse_dataset_score_options(std::span<const std::string> args) {
  DatasetScoreOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    if (i + 1 >= args.size()) throw UsageError("dataset score " + flag + ": missing value");
    const std::string& value = args[++i];
    if (flag == "--frames") {
      o.frames = value;
    } else if (flag == "--split") {
      if (value != "test" && value != "train" && value != "all") {
        throw UsageError("dataset score --split: expected test, train or all, got '" + value + "'");
      }
      o.split = value;
    } else if (flag == "--vocabulary-from") {
      o.vocabulary_from = value;
    } else if (flag == "--max-frames") {
      o.max_frames = parse_int(flag, value, 1);
    } else if (flag == "--model") {
      o.perception.clip_weights = value;
    } else if (flag == "--perception") {
      throw UsageError("dataset score: scores a CLIP model; --perception does not apply");
    } else if (!parse_perception_flag(flag, value, o.perception)) {
      throw UsageError("dataset score: unknown flag '" + flag + "'; see vlpg-nav dataset --help");
    }
  }
  if (o.frames.empty()) throw UsageError("dataset score: --frames DIR is required");
  o.perception.kind = "clip";
  return o;
}

int run_dataset_cli(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    out << dataset_usage();
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "render") {
    render_dataset(parse_dataset_render_options(args.subspan(1)), err);
    return 0;
  }
  if (args[0] == "score") {
    const DatasetScoreOptions options = parse_dataset_score_options(args.subspan(1));
    out << format_dataset_score(score_dataset(options, err), options);
    return 0;
  }
  throw UsageError("dataset: unknown subcommand '" + args[0] + "'; see vlpg-nav dataset --help");
}

}  // namespace vlpg::server
