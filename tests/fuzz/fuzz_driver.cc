// The seeded mutation harness behind every fuzz target when it is not built
// with libFuzzer:
//   <target> [--seconds=S] [--runs=N] [--seed=K] [--crash_dir=DIR] CORPUS...
// CORPUS: files or folders (read recursively) of valid inputs, e.g. the
// shipped specs, maps, scenarios and models. Each run takes a corpus entry,
// applies 1-6 random mutations (bit flips, interesting bytes, deletions,
// duplications, insertions, truncation, splicing with another entry,
// numbers swapped for extreme ones) and hands it to the target. The same
// seed gives the same inputs. On a crash (a signal, an escaped exception)
// the input is written to CRASH_DIR/crash-<target>-<run> and the process
// dies with the signal; at the end it prints runs, runs/s and "0 crashes".

#include <algorithm>
#include <cctype>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "tests/fuzz/fuzz_driver.h"

namespace {

// The input being run, for the crash handler (async-signal-safe write).
const std::string* g_input = nullptr;
char g_crash_path[4096] = {0};

void SaveInput() {
  if (g_input == nullptr || g_crash_path[0] == 0) return;
  const int fd = ::open(g_crash_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return;
  ssize_t ignored = ::write(fd, g_input->data(), g_input->size());
  (void)ignored;
  ::close(fd);
  const char msg[] = "\nfuzz: crash; the input is in ";
  ignored = ::write(2, msg, sizeof(msg) - 1);
  ignored = ::write(2, g_crash_path, std::strlen(g_crash_path));
  ignored = ::write(2, "\n", 1);
}

void OnSignal(int sig) {
  SaveInput();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void OnTerminate() {
  SaveInput();
  const char msg[] = "fuzz: an exception escaped the target\n";
  ssize_t ignored = ::write(2, msg, sizeof(msg) - 1);
  (void)ignored;
  std::abort();
}

std::vector<std::string> ReadCorpus(const std::vector<std::string>& roots) {
  std::vector<std::string> out;
  auto add = [&](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    out.push_back(ss.str());
  };
  for (const std::string& r : roots) {
    std::error_code ec;
    if (std::filesystem::is_directory(r, ec)) {
      for (const auto& e : std::filesystem::recursive_directory_iterator(r, ec)) {
        if (e.is_regular_file()) add(e.path());
      }
    } else if (std::filesystem::is_regular_file(r, ec)) {
      add(r);
    } else {
      std::fprintf(stderr, "fuzz: corpus entry %s: not found\n", r.c_str());
      std::exit(2);
    }
  }
  return out;
}

class Mutator {
 public:
  Mutator(uint64_t seed, const std::vector<std::string>* corpus)
      : rng_(seed), corpus_(corpus) {}

  std::string Next() {
    std::string s = (*corpus_)[Uniform(corpus_->size())];
    const int ops = 1 + static_cast<int>(Uniform(6));
    for (int i = 0; i < ops; ++i) Mutate(&s);
    return s;
  }

 private:
  size_t Uniform(size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<size_t>(0, n - 1)(rng_); }

  void Mutate(std::string* s) {
    static const char kInteresting[] = {0, '\xff', '"', '{', '}', '[', ']', ':', ',', '\n',
                                        '-', '9', '.', 'e', '\\', '#', ' ', '\x7f'};
    static const char* kNumbers[] = {"-1", "0", "1e308", "-1e308", "nan", "inf", "-inf",
                                     "99999999999999999999", "2147483648", "-2147483649",
                                     "1e-320", "0.0000001"};
    const size_t n = s->size();
    switch (Uniform(9)) {
      case 0:  // flip a bit
        if (n > 0) (*s)[Uniform(n)] ^= static_cast<char>(1u << Uniform(8));
        break;
      case 1:  // an interesting byte
        if (n > 0) (*s)[Uniform(n)] = kInteresting[Uniform(sizeof(kInteresting))];
        break;
      case 2: {  // delete a range
        if (n == 0) break;
        const size_t at = Uniform(n);
        s->erase(at, 1 + Uniform(std::min<size_t>(64, n - at)));
        break;
      }
      case 3: {  // duplicate a range
        if (n == 0) break;
        const size_t at = Uniform(n), len = 1 + Uniform(std::min<size_t>(64, n - at));
        s->insert(Uniform(n + 1), s->substr(at, len));
        break;
      }
      case 4: {  // insert random bytes
        std::string bytes(1 + Uniform(8), '\0');
        for (char& c : bytes) c = static_cast<char>(Uniform(256));
        s->insert(Uniform(n + 1), bytes);
        break;
      }
      case 5:  // truncate
        s->resize(Uniform(n + 1));
        break;
      case 6: {  // splice with another entry
        const std::string& other = (*corpus_)[Uniform(corpus_->size())];
        if (other.empty()) break;
        const size_t at = Uniform(other.size());
        s->insert(Uniform(n + 1), other.substr(at, 1 + Uniform(std::min<size_t>(256, other.size() - at))));
        break;
      }
      default: {  // a number swapped for an extreme one
        std::vector<size_t> starts;
        for (size_t i = 0; i < n; ++i) {
          if (std::isdigit(static_cast<unsigned char>((*s)[i])) &&
              (i == 0 || !std::isdigit(static_cast<unsigned char>((*s)[i - 1])))) {
            starts.push_back(i);
          }
        }
        if (starts.empty()) break;
        const size_t at = starts[Uniform(starts.size())];
        size_t end = at;
        while (end < n && (std::isdigit(static_cast<unsigned char>((*s)[end])) || (*s)[end] == '.')) ++end;
        s->replace(at, end - at, kNumbers[Uniform(sizeof(kNumbers) / sizeof(kNumbers[0]))]);
        break;
      }
    }
  }

  std::mt19937_64 rng_;
  const std::vector<std::string>* corpus_;
};

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 10;
  long long runs = 0;
  uint64_t seed = 1;
  std::string crash_dir = ".";
  std::vector<std::string> roots;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--seconds=", 0) == 0) {
      seconds = std::atof(a.c_str() + 10);
    } else if (a.rfind("--runs=", 0) == 0) {
      runs = std::atoll(a.c_str() + 7);
    } else if (a.rfind("--seed=", 0) == 0) {
      seed = std::strtoull(a.c_str() + 7, nullptr, 10);
    } else if (a.rfind("--crash_dir=", 0) == 0) {
      crash_dir = a.substr(12);
    } else if (a.rfind("--", 0) == 0) {
      std::fprintf(stderr, "usage: %s [--seconds=S] [--runs=N] [--seed=K] [--crash_dir=DIR] CORPUS...\n", argv[0]);
      return 2;
    } else {
      roots.push_back(a);
    }
  }
  const std::vector<std::string> corpus = ReadCorpus(roots);
  if (corpus.empty()) {
    std::fprintf(stderr, "fuzz: no corpus (give files or folders of valid inputs)\n");
    return 2;
  }
  const std::string name = std::filesystem::path(argv[0]).filename().string();
  for (int sig : {SIGSEGV, SIGABRT, SIGFPE, SIGBUS, SIGILL}) std::signal(sig, OnSignal);
  std::set_terminate(OnTerminate);
  // The corpus itself first: every valid input must pass.
  for (const std::string& entry : corpus) {
    g_input = &entry;
    std::snprintf(g_crash_path, sizeof(g_crash_path), "%s/crash-%s-corpus", crash_dir.c_str(), name.c_str());
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(entry.data()), entry.size());
  }
  Mutator mutator(seed, &corpus);
  const double start = Now();
  long long n = 0;
  while ((runs > 0 ? n < runs : Now() - start < seconds)) {
    const std::string input = mutator.Next();
    g_input = &input;
    std::snprintf(g_crash_path, sizeof(g_crash_path), "%s/crash-%s-%lld", crash_dir.c_str(), name.c_str(), n);
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(input.data()), input.size());
    ++n;
  }
  g_input = nullptr;
  const double took = Now() - start;
  std::printf("fuzz %s: %lld runs in %.1f s (%.0f runs/s), seed %llu, corpus %zu files: 0 crashes\n",
              name.c_str(), n, took, n / std::max(took, 1e-9), static_cast<unsigned long long>(seed),
              corpus.size());
  return 0;
}
