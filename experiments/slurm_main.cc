// bazel run //experiments:slurm -- (--spec=FILE --shards=N | --sweep=FILE)
//     --out=DIR [--partition=P] [--time=T] [--cpus_per_task=K] [--mem=M]
//     [--account=A] [--dry_run] [--wait]
// Sends a sharded experiment or a sweep to a Slurm cluster: an sbatch array
// job (task i runs shard i/N of the experiment, or sweep point i) and a merge
// job that starts when every task succeeded (afterok) and writes the summary
// (DIR/summary.csv, or DIR/sweep.csv). DIR must be on a file system the
// compute nodes share. The spec and the binaries are copied into DIR/slurm/,
// so later edits or rebuilds do not change what queued tasks run. A failed
// task can be resubmitted alone and the merge re-run (the commands are
// printed). See README "Running on a Slurm cluster".

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "core/file_io.h"
#include "core/process_setup.h"
#include "core/status_macros.h"
#include "experiments/experiment_runner.h"
#include "experiments/git_revision.h"
#include "experiments/sweep_runner.h"
#include "experiments/sweep_spec.pb.h"
#include "proto/experiment_spec.pb.h"
#include "proto/text_spec.h"

ABSL_FLAG(std::string, spec, "", "experiment spec to shard (with --shards)");
ABSL_FLAG(std::string, sweep, "", "sweep spec: one array task per point (or --shards)");
ABSL_FLAG(std::string, out, "", "results folder on a shared file system");
ABSL_FLAG(int, shards, 0,
          "array tasks: an experiment's shards (required with --spec); for a "
          "sweep, 0 = one task per point, N = points spread over N tasks");
ABSL_FLAG(int, episodes, 0, "episodes per planner and world (0 = the spec's)");
ABSL_FLAG(std::string, partition, "", "sbatch --partition");
ABSL_FLAG(std::string, time, "", "sbatch --time per task, e.g. 04:00:00");
ABSL_FLAG(int, cpus_per_task, 1, "sbatch --cpus-per-task (= worker threads per task)");
ABSL_FLAG(std::string, mem, "", "sbatch --mem per task, e.g. 4G");
ABSL_FLAG(std::string, account, "", "sbatch --account");
ABSL_FLAG(std::string, sbatch_options, "",
          "more #SBATCH options for both jobs, ';'-separated, e.g. "
          "\"--qos=short;--constraint=avx2\"");
ABSL_FLAG(std::string, workdir, "",
          "where tasks run, so the spec's relative paths (data/, learning/models/) "
          "resolve (default: the workspace)");
ABSL_FLAG(bool, dry_run, false, "write and print the scripts, submit nothing");
ABSL_FLAG(bool, wait, false, "wait for the merge job, then print the summary");
ABSL_FLAG(int, wait_timeout_s, 0, "with --wait: give up after this long (0: never)");

namespace aio {
namespace {

struct Launch {
  std::string name;
  std::string out;      // absolute
  std::string slurm;    // out/slurm
  std::string workdir;  // absolute
  std::string spec_copy;
  bool sweep = false;
  int tasks = 0;
  int shards = 0;  // sweep: 0 = per point
};

absl::StatusOr<std::string> Command(const std::string& cmd, int* exit_code) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen((cmd + " 2>&1").c_str(), "r"), pclose);
  if (!pipe) return absl::InternalError("cannot run: " + cmd);
  std::string out;
  char buf[512];
  while (fgets(buf, sizeof(buf), pipe.get())) out += buf;
  const int status = pclose(pipe.release());
  *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// A sibling binary of this one: in the runfiles (bazel run, bazel test) or
// beside argv[0].
absl::StatusOr<std::string> FindBinary(const std::string& argv0, const std::string& name) {
  std::vector<std::string> candidates = {
      JoinPath("experiments", name),
      JoinPath(argv0 + ".runfiles/__main__/experiments", name),
      JoinPath(DirName(argv0), name)};
  if (const char* dir = std::getenv("RUNFILES_DIR")) {
    candidates.push_back(JoinPath(JoinPath(dir, "__main__/experiments"), name));
  }
  std::error_code ec;
  for (const std::string& c : candidates) {
    if (std::filesystem::is_regular_file(c, ec)) return std::filesystem::absolute(c).string();
  }
  return absl::NotFoundError(absl::StrCat(
      "cannot find the ", name, " binary (looked in ", absl::StrJoin(candidates, ", "),
      "); run this through `bazel run //experiments:slurm`"));
}

std::string Header(const Launch& l, const std::string& job, const std::string& log,
                   bool array) {
  std::string h = absl::StrCat("#!/bin/bash\n#SBATCH --job-name=", job, "\n");
  if (array) absl::StrAppend(&h, "#SBATCH --array=0-", l.tasks - 1, "\n");
  absl::StrAppend(&h, "#SBATCH --output=", JoinPath(l.slurm, log), "\n");
  absl::StrAppend(&h, "#SBATCH --cpus-per-task=",
                  array ? absl::GetFlag(FLAGS_cpus_per_task) : 1, "\n");
  for (const auto& [flag, value] :
       {std::pair<const char*, std::string>{"partition", absl::GetFlag(FLAGS_partition)},
        {"time", absl::GetFlag(FLAGS_time)},
        {"mem", absl::GetFlag(FLAGS_mem)},
        {"account", absl::GetFlag(FLAGS_account)}}) {
    if (!value.empty()) absl::StrAppend(&h, "#SBATCH --", flag, "=", value, "\n");
  }
  for (absl::string_view extra :
       absl::StrSplit(absl::GetFlag(FLAGS_sbatch_options), ';', absl::SkipWhitespace())) {
    absl::StrAppend(&h, "#SBATCH ", absl::StripAsciiWhitespace(extra), "\n");
  }
  absl::StrAppend(&h, "# Written by //experiments:slurm at ", GitRevision(), ".\n");
  return h;
}

// The array task: one shard of the experiment or one sweep point (or shard
// of points). Its exit code lands in slurm/status/task-<i>.
std::string TaskScript(const Launch& l) {
  const std::string bin = JoinPath(l.slurm, "bin");
  std::string s = Header(l, "aio-" + l.name, "logs/task-%a.out", true);
  absl::StrAppend(&s, "# Resubmit one failed task: sbatch --array=I ", JoinPath(l.slurm, "run.sbatch"),
                  "\n# (it resumes; --parsable prints its id J), then the merge after it:\n"
                  "#   sbatch --dependency=afterok:J ", JoinPath(l.slurm, "merge.sbatch"),
                  "\nset -u\ncd ", Quote(l.workdir), " || exit 1\n",
                  "i=$SLURM_ARRAY_TASK_ID\n",
                  "threads=${SLURM_CPUS_PER_TASK:-1}\n");
  const int episodes = absl::GetFlag(FLAGS_episodes);
  const std::string ep = episodes > 0 ? absl::StrCat(" --episodes=", episodes) : "";
  if (l.sweep) {
    absl::StrAppend(&s, Quote(JoinPath(bin, "sweep")), " --sweep=", Quote(l.spec_copy),
                    " --out=", Quote(l.out),
                    l.shards > 0 ? absl::StrCat(" --shard=$i/", l.shards) : " --point=$i",
                    " --threads=$threads", ep, "\n");
  } else {
    absl::StrAppend(&s, Quote(JoinPath(bin, "run")), " --spec=", Quote(l.spec_copy),
                    " --out=", Quote(JoinPath(l.out, "shards")), "/$i --shard=$i/", l.tasks,
                    " --resume --threads=$threads", ep, "\n");
  }
  absl::StrAppend(&s, "rc=$?\nmkdir -p ", Quote(JoinPath(l.slurm, "status")), "\necho $rc > ",
                  Quote(JoinPath(l.slurm, "status")), "/task-$i\nexit $rc\n");
  return s;
}

// The merge: the shards' episodes into one episodes.csv + summary.csv, or
// the sweep's points into sweep.csv.
std::string MergeScript(const Launch& l) {
  const std::string bin = JoinPath(l.slurm, "bin");
  std::string s = Header(l, "aio-" + l.name + "-merge", "logs/merge.out", false);
  absl::StrAppend(&s, "set -u\ncd ", Quote(l.workdir), " || exit 1\n");
  if (l.sweep) {
    absl::StrAppend(&s, Quote(JoinPath(bin, "sweep")), " --sweep=", Quote(l.spec_copy),
                    " --out=", Quote(l.out), " --merge\n");
  } else {
    std::vector<std::string> files;
    for (int i = 0; i < l.tasks; ++i) {
      files.push_back(Quote(JoinPath(l.out, absl::StrCat("shards/", i, "/episodes.csv"))));
    }
    absl::StrAppend(&s, Quote(JoinPath(bin, "summarize")), " ", absl::StrJoin(files, " "),
                    " --out=", Quote(l.out), " && cp ",
                    Quote(JoinPath(l.out, "shards/0/spec.textproto")), " ",
                    Quote(JoinPath(l.out, "shards/0/revision.txt")), " ", Quote(l.out), "\n");
  }
  absl::StrAppend(&s, "rc=$?\nmkdir -p ", Quote(JoinPath(l.slurm, "status")), "\necho $rc > ",
                  Quote(JoinPath(l.slurm, "status/merge")), "\nexit $rc\n");
  return s;
}

absl::StatusOr<std::string> Submit(const std::vector<std::string>& args) {
  int code = 0;
  const std::string cmd = "sbatch --parsable " + absl::StrJoin(args, " ");
  auto out = Command(cmd, &code);
  if (!out.ok()) return out.status();
  if (code != 0) {
    return absl::UnavailableError(absl::StrCat(cmd, " failed (exit ", code, "): ", *out));
  }
  // "<id>" or "<id>;<cluster>"
  std::string id(absl::StripAsciiWhitespace(*out));
  id = id.substr(0, id.find(';'));
  int64_t number;
  if (!absl::SimpleAtoi(id, &number)) {
    return absl::UnavailableError(absl::StrCat(cmd, ": unexpected answer: ", *out));
  }
  return id;
}

std::string ReadStatus(const Launch& l, const std::string& name) {
  auto text = ReadFileToString(JoinPath(JoinPath(l.slurm, "status"), name));
  return text.ok() ? std::string(absl::StripAsciiWhitespace(*text)) : "";
}

// Polls squeue until both jobs have left the queue, then reads the exit
// codes the scripts recorded (no accounting daemon needed).
int Wait(const Launch& l, const std::string& array_id, const std::string& merge_id) {
  const auto start = std::chrono::steady_clock::now();
  const int timeout = absl::GetFlag(FLAGS_wait_timeout_s);
  std::string last;
  while (true) {
    int code = 0;
    auto queued = Command("squeue -h -o '%i %T' -j " + array_id + "," + merge_id, &code);
    std::string q = queued.ok() ? std::string(absl::StripAsciiWhitespace(*queued)) : "";
    if (code != 0 && q.find("Invalid job id") != std::string::npos) q.clear();
    if (q.empty()) break;
    const int n = static_cast<int>(std::vector<std::string>(absl::StrSplit(q, '\n')).size());
    const std::string now = absl::StrCat(n, " job(s) queued or running");
    if (now != last) std::fprintf(stderr, "[slurm] %s\n", now.c_str());
    last = now;
    const double waited = std::chrono::duration<double>(
                              std::chrono::steady_clock::now() - start).count();
    if (timeout > 0 && waited > timeout) {
      std::fprintf(stderr, "[slurm] still running after %d s; not waiting longer\n", timeout);
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  std::vector<std::string> failed;
  for (int i = 0; i < l.tasks; ++i) {
    const std::string rc = ReadStatus(l, absl::StrCat("task-", i));
    if (rc != "0") failed.push_back(absl::StrCat(i, rc.empty() ? "(no exit code)" : "(exit " + rc + ")"));
  }
  if (!failed.empty()) {
    std::fprintf(stderr,
                 "[slurm] task(s) failed: %s; logs %s/logs/task-I.out. Resubmit: "
                 "sbatch --parsable --array=I %s/run.sbatch (prints J), then "
                 "sbatch --dependency=afterok:J %s/merge.sbatch\n",
                 absl::StrJoin(failed, " ").c_str(), l.slurm.c_str(), l.slurm.c_str(),
                 l.slurm.c_str());
    return 1;
  }
  if (ReadStatus(l, "merge") != "0") {
    std::fprintf(stderr, "[slurm] the merge failed or did not run: %s/logs/merge.out\n",
                 l.slurm.c_str());
    return 1;
  }
  auto log = ReadFileToString(JoinPath(l.slurm, "logs/merge.out"));
  if (log.ok()) std::printf("%s", log->c_str());
  std::printf("merged: %s\n",
              JoinPath(l.out, l.sweep ? "sweep.csv" : "summary.csv").c_str());
  return 0;
}

int Fail(const absl::Status& s) {
  std::fprintf(stderr, "error: %s\n", std::string(s.message()).c_str());
  return 1;
}

absl::Status Prepare(const std::string& argv0, Launch* l) {
  const std::string spec_flag = absl::GetFlag(FLAGS_spec);
  const std::string sweep_flag = absl::GetFlag(FLAGS_sweep);
  if (spec_flag.empty() == sweep_flag.empty()) {
    return absl::InvalidArgumentError("give exactly one of --spec=FILE and --sweep=FILE");
  }
  if (absl::GetFlag(FLAGS_out).empty()) {
    return absl::InvalidArgumentError("--out=DIR is required (on a shared file system)");
  }
  l->out = std::filesystem::absolute(ResolveOutputPath(absl::GetFlag(FLAGS_out))).string();
  l->slurm = JoinPath(l->out, "slurm");
  std::string workdir = absl::GetFlag(FLAGS_workdir);
  if (workdir.empty()) {
    const char* ws = std::getenv("BUILD_WORKSPACE_DIRECTORY");
    workdir = ws ? ws : std::filesystem::current_path().string();
  }
  l->workdir = std::filesystem::absolute(workdir).string();
  l->sweep = !sweep_flag.empty();
  l->shards = absl::GetFlag(FLAGS_shards);
  std::string spec_text;
  if (l->sweep) {
    experiments::SweepSpec spec;
    RETURN_IF_ERROR(ReadTextSpecFile(ResolveInputPath(sweep_flag), &spec));
    ASSIGN_OR_RETURN(const ResolvedSweep sweep, ResolveSweep(spec, sweep_flag));
    l->name = sweep.name;
    const int points = static_cast<int>(sweep.points.size());
    if (l->shards < 0 || l->shards > points) {
      return absl::InvalidArgumentError(absl::StrCat(
          "--shards=", l->shards, ": the sweep has ", points, " points (0 = one task each)"));
    }
    l->tasks = l->shards > 0 ? l->shards : points;
    spec_text = ToTextSpec(sweep.spec);  // the base inline: no file left to change
    l->spec_copy = JoinPath(l->slurm, "sweep.textproto");
  } else {
    proto::ExperimentSpec spec;
    RETURN_IF_ERROR(ReadTextSpecFile(ResolveInputPath(spec_flag), &spec));
    RETURN_IF_ERROR(CheckExperimentSpec(spec, spec_flag));
    if (l->shards < 1) {
      return absl::InvalidArgumentError("--spec needs --shards=N (N >= 1 array tasks)");
    }
    l->name = spec.name();
    l->tasks = l->shards;
    spec_text = ToTextSpec(spec);
    l->spec_copy = JoinPath(l->slurm, "spec.textproto");
  }
  if (absl::GetFlag(FLAGS_dry_run)) return absl::OkStatus();
  for (const char* sub : {"bin", "logs", "status"}) {
    RETURN_IF_ERROR(MakeDirs(JoinPath(l->slurm, sub)));
  }
  // Exit codes of an earlier submission would be read as this one's.
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(JoinPath(l->slurm, "status"), ec)) {
    std::filesystem::remove(e.path(), ec);
  }
  RETURN_IF_ERROR(WriteFileAtomic(l->spec_copy, spec_text));
  for (const char* name : {"run", "summarize", "sweep"}) {
    ASSIGN_OR_RETURN(const std::string from, FindBinary(argv0, name));
    const std::string to = JoinPath(JoinPath(l->slurm, "bin"), name);
    std::filesystem::copy_file(from, to, std::filesystem::copy_options::overwrite_existing, ec);
    if (ec) {
      return absl::PermissionDeniedError(
          absl::StrCat("copy ", from, " -> ", to, ": ", ec.message()));
    }
  }
  return absl::OkStatus();
}

}  // namespace
}  // namespace aio

int main(int argc, char** argv) {
  aio::ConfigureProcess(argc, argv);
  absl::SetProgramUsageMessage(
      "Sends an experiment (sharded) or a sweep to Slurm: an array job + a merge job.\n"
      "  bazel run //experiments:slurm -- --sweep=experiments/sweeps/pedestrian_speed.textproto "
      "--out=/shared/pedestrian_speed --partition=cpu --time=04:00:00");
  absl::ParseCommandLine(argc, argv);
  aio::Launch l;
  if (absl::Status s = aio::Prepare(argv[0], &l); !s.ok()) return aio::Fail(s);
  const std::string task = aio::TaskScript(l), merge = aio::MergeScript(l);
  if (absl::GetFlag(FLAGS_dry_run)) {
    std::printf("# %s/run.sbatch (%d array tasks)\n%s\n# %s/merge.sbatch (afterok)\n%s",
                l.slurm.c_str(), l.tasks, task.c_str(), l.slurm.c_str(), merge.c_str());
    return 0;
  }
  const std::string run_path = aio::JoinPath(l.slurm, "run.sbatch");
  const std::string merge_path = aio::JoinPath(l.slurm, "merge.sbatch");
  for (const auto& [path, text] : {std::pair{run_path, task}, std::pair{merge_path, merge}}) {
    if (absl::Status s = aio::WriteFileAtomic(path, text); !s.ok()) return aio::Fail(s);
  }
  auto array_id = aio::Submit({aio::Quote(run_path)});
  if (!array_id.ok()) return aio::Fail(array_id.status());
  auto merge_id = aio::Submit({"--dependency=afterok:" + *array_id, "--kill-on-invalid-dep=yes",
                               aio::Quote(merge_path)});
  if (!merge_id.ok()) return aio::Fail(merge_id.status());
  const std::string jobs = absl::StrCat("array ", *array_id, " (", l.tasks, " tasks)\nmerge ",
                                        *merge_id, " (afterok:", *array_id, ")\n");
  if (absl::Status s = aio::WriteFileAtomic(aio::JoinPath(l.slurm, "jobs.txt"), jobs); !s.ok()) {
    return aio::Fail(s);
  }
  std::printf(
      "submitted %s: array job %s (%d tasks), merge job %s after it\n"
      "  watch:    squeue -j %s,%s\n"
      "  logs:     %s/logs/\n"
      "  a task failed? sbatch --parsable --array=I %s   (it resumes; prints J),\n"
      "                 then sbatch --dependency=afterok:J %s\n"
      "  results:  %s/%s when the merge has run\n",
      l.name.c_str(), array_id->c_str(), l.tasks, merge_id->c_str(), array_id->c_str(),
      merge_id->c_str(), l.slurm.c_str(), run_path.c_str(), merge_path.c_str(), l.out.c_str(),
      l.sweep ? "sweep.csv" : "summary.csv");
  if (absl::GetFlag(FLAGS_wait)) return aio::Wait(l, *array_id, *merge_id);
  return 0;
}
