#include "experiments/sweep_runner.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "core/file_io.h"
#include "core/status_macros.h"
#include "experiments/experiment_runner.h"
#include "experiments/results_table.h"
#include "learning/trainer.h"
#include "proto/field_path.h"
#include "proto/text_spec.h"

namespace aio {
namespace {

constexpr char kDoneFile[] = "point_done.txt";

// The axis' column name: its own, or the path's last field name.
std::string AxisName(const experiments::SweepAxis& axis) {
  if (!axis.name().empty()) return axis.name();
  std::string last = std::vector<std::string>(absl::StrSplit(axis.path(), '.')).back();
  return last.substr(0, last.find('['));
}

// A value as it appears in a folder name: a path's file stem, and only
// characters every file system takes.
std::string FolderLabel(const std::string& value) {
  std::string v = value;
  if (v.find('/') != std::string::npos) {
    v = std::filesystem::path(v).stem().string();
  }
  std::string out;
  for (char c : v) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '.' ||
                      c == '-' || c == '_';
    out += keep ? c : '_';
  }
  if (out.size() > 40) out.resize(40);
  return out.empty() ? "_" : out;
}

std::string CsvField(const std::string& v) {
  if (v.find_first_of(",\"\n") == std::string::npos) return v;
  std::string quoted = "\"";
  for (char c : v) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// Index tuples of the points: every combination (GRID) or the i-th of each
// axis (ZIP).
absl::StatusOr<std::vector<std::vector<int>>> Combinations(
    const experiments::SweepSpec& spec, const std::string& source) {
  std::vector<std::vector<int>> combos;
  const int n = spec.axes_size();
  if (n == 0) return std::vector<std::vector<int>>{{}};
  if (spec.combine() == experiments::SweepSpec::ZIP) {
    const int len = spec.axes(0).values_size();
    for (int a = 1; a < n; ++a) {
      if (spec.axes(a).values_size() != len) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "%s: combine: ZIP needs axes of equal length; axes[0] (%s) has %d "
            "values, axes[%d] (%s) has %d",
            source, AxisName(spec.axes(0)), len, a, AxisName(spec.axes(a)),
            spec.axes(a).values_size()));
      }
    }
    for (int i = 0; i < len; ++i) combos.push_back(std::vector<int>(n, i));
    return combos;
  }
  std::vector<int> idx(n, 0);
  while (true) {
    combos.push_back(idx);
    int a = n - 1;
    while (a >= 0 && ++idx[a] == spec.axes(a).values_size()) idx[a--] = 0;
    if (a < 0) break;
  }
  return combos;
}

bool PointDone(const std::string& out_dir, const SweepPoint& p) {
  std::error_code ec;
  return std::filesystem::exists(JoinPath(JoinPath(out_dir, p.folder), kDoneFile), ec);
}

// The rows a finished point adds to sweep.csv: its header and data lines.
absl::StatusOr<std::pair<std::string, std::vector<std::string>>> PointRows(
    const ResolvedSweep& sweep, const std::string& out_dir, const SweepPoint& p) {
  const std::string file = JoinPath(JoinPath(out_dir, p.folder),
                                    sweep.training ? "eval.csv" : "summary.csv");
  ASSIGN_OR_RETURN(const std::string text, ReadFileToString(file));
  std::vector<std::string> lines;
  for (absl::string_view l : absl::StrSplit(text, '\n', absl::SkipEmpty())) {
    lines.emplace_back(l);
  }
  if (lines.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(file, ": empty (no header)"));
  }
  std::vector<std::string> data(lines.begin() + 1, lines.end());
  if (sweep.training && data.size() > 1) data = {data.back()};  // final evaluation
  return std::make_pair(lines[0], data);
}

}  // namespace

absl::StatusOr<ResolvedSweep> ResolveSweep(const experiments::SweepSpec& input,
                                           const std::string& source) {
  ResolvedSweep out;
  out.spec = input;
  experiments::SweepSpec& spec = out.spec;
  out.name = spec.name();
  switch (spec.base_case()) {
    case experiments::SweepSpec::kExperimentPath: {
      proto::ExperimentSpec base;
      RETURN_IF_ERROR(ReadTextSpecFile(ResolveInputPath(spec.experiment_path()), &base));
      *spec.mutable_experiment() = base;
      break;
    }
    case experiments::SweepSpec::kTrainPath: {
      learning::TrainSpec base;
      RETURN_IF_ERROR(ReadTextSpecFile(ResolveInputPath(spec.train_path()), &base));
      *spec.mutable_train() = base;
      break;
    }
    case experiments::SweepSpec::kTrain:
      RETURN_IF_ERROR(ResolveTextSpecBase(absl::StrCat(source, ": train"), spec.mutable_train()));
      break;
    case experiments::SweepSpec::kExperiment:
      break;
    case experiments::SweepSpec::BASE_NOT_SET:
      return absl::InvalidArgumentError(absl::StrCat(
          source, ": needs a base: experiment, experiment_path, train or train_path"));
  }
  out.training = spec.has_train();
  if (spec.replicates() < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat(source, ": replicates = ", spec.replicates(), ": must be >= 1"));
  }
  std::set<std::string> names;
  for (int a = 0; a < spec.axes_size(); ++a) {
    const experiments::SweepAxis& axis = spec.axes(a);
    if (axis.path().empty() || axis.values_size() == 0) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: axes[%d]: needs a path and at least one value", source, a));
    }
    const std::string name = AxisName(axis);
    if (!names.insert(name).second || name == "point" || name == "replicate") {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: axes[%d]: column name \"%s\" is taken; give the axis a `name`",
          source, a, name));
    }
    out.columns.push_back(name);
  }
  if (spec.replicates() > 1) out.columns.push_back("replicate");
  ASSIGN_OR_RETURN(const auto combos, Combinations(spec, source));

  for (const std::vector<int>& combo : combos) {
    for (int r = 0; r < spec.replicates(); ++r) {
      SweepPoint p;
      p.index = static_cast<int>(out.points.size());
      p.experiment = spec.experiment();
      p.train = spec.train();
      google::protobuf::Message* base =
          out.training ? static_cast<google::protobuf::Message*>(&p.train)
                       : static_cast<google::protobuf::Message*>(&p.experiment);
      std::vector<std::string> parts;
      for (int a = 0; a < spec.axes_size(); ++a) {
        const std::string& value = spec.axes(a).values(combo[a]);
        if (absl::Status s = SetFieldPath(base, spec.axes(a).path(), value); !s.ok()) {
          return absl::InvalidArgumentError(absl::StrFormat(
              "%s: axes[%d] (%s): %s", source, a, out.columns[a], s.message()));
        }
        p.values.push_back(value);
        parts.push_back(absl::StrCat(out.columns[a], "=", FolderLabel(value)));
      }
      if (spec.replicates() > 1) {
        const uint64_t shift = static_cast<uint64_t>(r) * spec.seed_stride();
        if (out.training) {
          p.train.set_seed(p.train.seed() + shift);
        } else {
          p.experiment.set_seed(p.experiment.seed() + shift);
        }
        p.values.push_back(absl::StrCat(r));
        parts.push_back(absl::StrCat("r=", r));
      }
      p.folder = absl::StrFormat("%03d", p.index);
      if (!parts.empty()) absl::StrAppend(&p.folder, "_", absl::StrJoin(parts, ","));
      const std::string where = absl::StrCat(source, ": point ", p.folder);
      if (out.training) {
        if (absl::Status s = ValidateTrainSpec(p.train); !s.ok()) {
          return absl::InvalidArgumentError(absl::StrCat(where, ": ", s.message()));
        }
      } else {
        p.experiment.set_name(absl::StrCat(out.name, "/", p.folder));
        RETURN_IF_ERROR(CheckExperimentSpec(p.experiment, where));
      }
      out.points.push_back(std::move(p));
    }
  }
  return out;
}

absl::Status WriteSweepCsv(const ResolvedSweep& sweep, const std::string& out_dir,
                           bool require_all) {
  std::string header, body;
  std::vector<std::string> missing;
  for (const SweepPoint& p : sweep.points) {
    if (!PointDone(out_dir, p)) {
      missing.push_back(p.folder);
      continue;
    }
    ASSIGN_OR_RETURN(const auto rows, PointRows(sweep, out_dir, p));
    if (header.empty()) {
      header = rows.first;
    } else if (rows.first != header) {
      return absl::FailedPreconditionError(absl::StrCat(
          JoinPath(out_dir, p.folder), ": its ",
          sweep.training ? "eval.csv" : "summary.csv",
          " has other columns than the points before it (written by another version?)"));
    }
    std::string prefix = CsvField(p.folder);
    for (const std::string& v : p.values) absl::StrAppend(&prefix, ",", CsvField(v));
    for (const std::string& line : rows.second) absl::StrAppend(&body, prefix, ",", line, "\n");
  }
  std::string columns = "point";
  for (const std::string& c : sweep.columns) absl::StrAppend(&columns, ",", CsvField(c));
  if (!header.empty()) {
    RETURN_IF_ERROR(WriteFileAtomic(JoinPath(out_dir, "sweep.csv"),
                                    absl::StrCat(columns, ",", header, "\n", body)));
  }
  if (require_all && !missing.empty()) {
    const size_t shown = std::min<size_t>(missing.size(), 8);
    return absl::FailedPreconditionError(absl::StrFormat(
        "%s: %d of %d points not finished (%s%s); run them (sweep --resume, or "
        "resubmit their array tasks), then merge again",
        out_dir, missing.size(), sweep.points.size(),
        absl::StrJoin(missing.begin(), missing.begin() + shown, " "),
        missing.size() > shown ? " ..." : ""));
  }
  return absl::OkStatus();
}

std::string FormatSweepTable(const ResolvedSweep& sweep, const std::string& sweep_csv) {
  std::vector<std::string> lines = absl::StrSplit(sweep_csv, '\n', absl::SkipEmpty());
  if (lines.empty()) return "";
  const std::vector<std::string> head = SplitCsvLine(lines[0]);
  auto col = [&](const std::string& name) {
    return static_cast<int>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  const int first_data = 1 + static_cast<int>(sweep.columns.size());
  // One column per point label, one row per (planner, map, agents), or per
  // point for training sweeps.
  std::vector<std::string> point_labels;
  std::map<std::string, std::string> label_of;
  for (const SweepPoint& p : sweep.points) {
    std::vector<std::string> kv;
    for (size_t c = 0; c < sweep.columns.size(); ++c) {
      kv.push_back(absl::StrCat(sweep.columns[c], "=", p.values[c]));
    }
    label_of[p.folder] = kv.empty() ? p.folder : absl::StrJoin(kv, " ");
  }
  std::string out;
  if (sweep.training) {
    const int sr = col("success_rate"), cr = col("collision_rate"), st = col("env_steps");
    absl::StrAppend(&out, absl::StrFormat("%-40s %12s %8s %8s\n", "point", "env_steps",
                                          "success", "coll"));
    for (size_t i = 1; i < lines.size(); ++i) {
      const auto f = SplitCsvLine(lines[i]);
      auto at = [&](int c) { return c < static_cast<int>(f.size()) ? f[c] : ""; };
      absl::StrAppend(&out, absl::StrFormat("%-40s %12s %8s %8s\n", label_of[f[0]],
                                            at(st), at(sr), at(cr)));
    }
    return out;
  }
  const int planner = col("planner"), map = col("map"), agents = col("agents"),
            success = col("success_rate"), coll = col("collisions_per_episode");
  std::vector<std::vector<std::string>> data;
  for (size_t i = 1; i < lines.size(); ++i) {
    auto f = SplitCsvLine(lines[i]);
    if (static_cast<int>(f.size()) > std::max({planner, map, agents, success, coll}) &&
        static_cast<int>(f.size()) >= first_data) {
      data.push_back(std::move(f));
    }
  }
  // A row is (planner, map, agents); where the sweep itself changes a map's
  // agent count (an axis over obstacles), (planner, map).
  std::map<std::string, std::map<std::string, std::set<std::string>>> agents_of;
  for (const auto& f : data) agents_of[f[map]][f[0]].insert(f[agents]);
  std::set<std::string> varies;
  for (const auto& [m, by_point] : agents_of) {
    for (const auto& [point, set] : by_point) {
      if (set != by_point.begin()->second) varies.insert(m);
    }
  }
  std::vector<std::string> rows;
  std::map<std::string, std::map<std::string, std::string>> cells;
  for (const auto& f : data) {
    const std::string row =
        varies.count(f[map]) ? absl::StrCat(f[planner], " ", f[map])
                             : absl::StrCat(f[planner], " ", f[map], " ", f[agents]);
    if (!cells.count(row)) rows.push_back(row);
    const std::string& label = label_of[f[0]];
    if (std::find(point_labels.begin(), point_labels.end(), label) == point_labels.end()) {
      point_labels.push_back(label);
    }
    double s = 0, c = 0;
    absl::SimpleAtod(f[success], &s);
    absl::SimpleAtod(f[coll], &c);
    cells[row][label] = absl::StrFormat("%.2f / %.2f", s, c);
  }
  absl::StrAppend(&out, "success / collisions per episode\n");
  size_t width = 14;
  for (const auto& l : point_labels) width = std::max(width, l.size());
  absl::StrAppend(&out, absl::StrFormat("%-32s", "planner map agents"));
  for (const auto& l : point_labels) absl::StrAppend(&out, " ", absl::StrFormat("%*s", width, l));
  absl::StrAppend(&out, "\n");
  for (const auto& row : rows) {
    absl::StrAppend(&out, absl::StrFormat("%-32s", row));
    for (const auto& l : point_labels) {
      const auto it = cells[row].find(l);
      absl::StrAppend(&out, " ", absl::StrFormat("%*s", width,
                                                 it == cells[row].end() ? "-" : it->second));
    }
    absl::StrAppend(&out, "\n");
  }
  return out;
}

absl::Status RunSweep(const ResolvedSweep& sweep, const SweepRunOptions& options) {
  if (options.shard_count < 1 || options.shard_index < 0 ||
      options.shard_index >= options.shard_count) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--shard=", options.shard_index, "/", options.shard_count, ": need 0 <= I < N"));
  }
  if (options.point >= static_cast<int>(sweep.points.size())) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "--point=%d: the sweep has %d points (0..%d)", options.point,
        sweep.points.size(), sweep.points.size() - 1));
  }
  RETURN_IF_ERROR(MakeDirs(options.out_dir));
  RETURN_IF_ERROR(WriteTextSpecFileAtomic(JoinPath(options.out_dir, "sweep.textproto"),
                                          sweep.spec));
  std::string points_csv = "point";
  for (const std::string& c : sweep.columns) absl::StrAppend(&points_csv, ",", CsvField(c));
  absl::StrAppend(&points_csv, "\n");
  for (const SweepPoint& p : sweep.points) {
    absl::StrAppend(&points_csv, CsvField(p.folder));
    for (const std::string& v : p.values) absl::StrAppend(&points_csv, ",", CsvField(v));
    absl::StrAppend(&points_csv, "\n");
  }
  RETURN_IF_ERROR(WriteFileAtomic(JoinPath(options.out_dir, "points.csv"), points_csv));

  const int total = static_cast<int>(sweep.points.size());
  for (const SweepPoint& p : sweep.points) {
    if (options.point >= 0 ? p.index != options.point
                           : p.index % options.shard_count != options.shard_index) {
      continue;
    }
    const std::string dir = JoinPath(options.out_dir, p.folder);
    // A finished training is skipped. An experiment point always resumes: a
    // finished one has nothing left to run and only rewrites its results,
    // one run again with more --episodes continues where it ended.
    if (sweep.training && PointDone(options.out_dir, p)) {
      if (!options.quiet) {
        std::fprintf(stderr, "[sweep %s] point %d/%d %s: finished before, skipped\n",
                     sweep.name.c_str(), p.index + 1, total, p.folder.c_str());
      }
      continue;
    }
    if (!options.quiet) {
      std::fprintf(stderr, "[sweep %s] point %d/%d %s\n", sweep.name.c_str(),
                   p.index + 1, total, p.folder.c_str());
    }
    // Not finished until this run of it ends (its results may change).
    std::error_code ec;
    std::filesystem::remove(JoinPath(dir, kDoneFile), ec);
    if (sweep.training) {
      TrainOptions t;
      t.out_dir = dir;
      t.quiet = options.quiet;
      t.resume = true;  // the newest checkpoint, if any
      RETURN_IF_ERROR(Train(p.train, t));
    } else {
      RunOptions r;
      r.out_dir = dir;
      r.threads = options.threads;
      r.episodes = options.episodes;
      r.trajectories = options.trajectories;
      r.resume = true;
      r.quiet = options.quiet;
      r.print_summary = false;
      r.revision = options.revision;
      r.spec_source = absl::StrCat(sweep.name, " point ", p.folder);
      RETURN_IF_ERROR(RunExperiment(p.experiment, r));
    }
    RETURN_IF_ERROR(WriteFileAtomic(JoinPath(dir, kDoneFile), options.revision + "\n"));
  }
  return WriteSweepCsv(sweep, options.out_dir, /*require_all=*/false);
}

}  // namespace aio
